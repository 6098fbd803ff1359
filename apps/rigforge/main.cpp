#include "cli.hpp"

int main(int argc, char** argv) { return rigforge::cli::run(argc, argv); }
