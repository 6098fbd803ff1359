#pragma once

// A job's key (what its outputs were made from) and the record beside its output that stores it.

#include <string>

#include "rigforge/batch/batch_plan.hpp"
#include "rigforge/core/result.hpp"
#include "rigforge/document/content_hash.hpp"

namespace rigforge::batch {

// FNV-1a of RigForge's version, the job's kind, its group's options with every default (and the bytes of the
// files they name), its inputs' bytes, its clip, the output's format and whether it writes a report. Errors:
// an input that cannot be read (not made yet, or missing), named.
Result<std::string> jobKey(const BatchPlan& plan, const BatchJob& job, FileHashes& hashes);

// The key in the job's record, or "" when the record or an output is missing or unreadable.
std::string recordedKey(const BatchJob& job);

// True when the outputs exist and were made with `key`.
bool upToDate(const BatchJob& job, const std::string& key);

// Writes the record (key, job name, inputs, time) atomically.
Status writeJobRecord(const BatchJob& job, const std::string& key);

}  // namespace rigforge::batch
