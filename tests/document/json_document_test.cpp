#include "rigforge/document/json_document.hpp"

#include <gtest/gtest.h>

#include "support/test_paths.hpp"

namespace rigforge {
namespace {

TEST(JsonDocument, RoundTripsThroughAFile) {
  JsonDocument document{"chain-map", 1, {{"chains", {{"leg.L", "LeftUpLeg"}}}}};
  const std::string path = testing::outputDir("json_round_trip") + "/map.json";
  ASSERT_TRUE(saveJsonDocument(document, path).ok());
  Result<JsonDocument> read = loadJsonDocument(path, "chain-map", 1);
  ASSERT_TRUE(read.ok()) << read.error().toString();
  EXPECT_EQ(read->version, 1);
  EXPECT_EQ(read->body["chains"]["leg.L"], "LeftUpLeg");
}

TEST(JsonDocument, SyntaxErrorNamesTheLine) {
  Result<JsonDocument> read =
      parseJsonDocument("{\n  \"rigforge\": \"config\",\n  \"version\": 1,,\n}", "c.json", "config", 1);
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.error().code, ErrorCode::kParse);
  EXPECT_EQ(read.error().file, "c.json");
  EXPECT_EQ(read.error().location, "3");
}

TEST(JsonDocument, RejectsWrongKindMissingAndNewerVersion) {
  Result<JsonDocument> wrongKind =
      parseJsonDocument(R"({"rigforge": "armature", "version": 1})", "a.json", "config", 1);
  ASSERT_FALSE(wrongKind.ok());
  EXPECT_EQ(wrongKind.error().location, "/rigforge");

  Result<JsonDocument> noVersion = parseJsonDocument(R"({"rigforge": "config"})", "a.json", "config", 1);
  ASSERT_FALSE(noVersion.ok());
  EXPECT_EQ(noVersion.error().location, "/version");

  Result<JsonDocument> newer =
      parseJsonDocument(R"({"rigforge": "config", "version": 7})", "a.json", "config", 2);
  ASSERT_FALSE(newer.ok());
  EXPECT_EQ(newer.error().code, ErrorCode::kUnsupported);
  EXPECT_NE(newer.error().message.find("found 7"), std::string::npos);

  EXPECT_FALSE(parseJsonDocument("[1, 2]", "a.json", "config", 1).ok());
}

TEST(JsonFieldReader, ReportsTypeErrorsAndUnknownKeysByPath) {
  const nlohmann::json object = {{"solver", "fabrik"}, {"iterations", "many"}, {"tolerence", 0.1}};
  JsonFieldReader reader(object, "/chains/2", "armature.json");
  EXPECT_EQ(reader.get<std::string>("solver", "dls"), "fabrik");
  EXPECT_EQ(reader.get<int>("iterations", 50), 50);
  EXPECT_DOUBLE_EQ(reader.get<double>("tolerance", 1e-4), 1e-4);
  ASSERT_FALSE(reader.status().ok());
  EXPECT_EQ(reader.status().error().location, "/chains/2/iterations");
  EXPECT_EQ(reader.unknownKeys(), (std::vector<std::string>{"/chains/2/tolerence"}));
}

TEST(JsonFieldReader, IntegersMustBeWholeAndInRangeAndFloatsFinite) {
  const nlohmann::json object = nlohmann::json::parse(
      R"({"half": 2.5, "huge": 1e300, "wide": 4294967296, "below": -1, "fine": 7, "far": 1e300})");
  for (const char* key : {"half", "huge", "wide"}) {
    JsonFieldReader reader(object, "", "x.json");
    EXPECT_EQ(reader.get<int>(key, 3), 3) << key;
    ASSERT_FALSE(reader.status().ok()) << key;
    EXPECT_EQ(reader.status().error().location, std::string("/") + key);
    EXPECT_NE(reader.status().error().message.find("expected an integer"), std::string::npos);
  }
  JsonFieldReader reader(object, "", "x.json");
  EXPECT_EQ(reader.get<int>("fine", 0), 7);
  EXPECT_EQ(reader.get<double>("far", 0.0), 1e300);
  EXPECT_TRUE(reader.status().ok());
  EXPECT_EQ(reader.get<unsigned>("below", 5u), 5u);
  EXPECT_EQ(reader.get<float>("far", 1.0f), 1.0f);
  EXPECT_EQ(reader.status().error().location, "/below");
}

TEST(JsonDocument, NumberOverflowingADoubleIsAParseErrorWithItsLine) {
  const Result<JsonDocument> read =
      parseJsonDocument("{\"rigforge\": \"config\",\n\"version\": 1,\n\"x\": 1e999}", "c.json", "config", 1);
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.error().code, ErrorCode::kParse);
  EXPECT_EQ(read.error().location, "3");
}

TEST(JsonFieldReader, RequireReportsMissingKey) {
  const nlohmann::json object = {{"a", 1}};
  JsonFieldReader reader(object, "", "x.json");
  EXPECT_EQ(reader.require<int>("a"), 1);
  reader.require<int>("b");
  ASSERT_FALSE(reader.status().ok());
  EXPECT_EQ(reader.status().error().location, "/b");
}

}  // namespace
}  // namespace rigforge
