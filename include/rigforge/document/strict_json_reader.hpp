#pragma once

// Reading a nested JSON file (a study, a batch manifest) whose every object may hold only the keys its reader
// asks for.

#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "rigforge/core/result.hpp"
#include "rigforge/document/json_document.hpp"

namespace rigforge {

// Walks a JSON tree with a JsonFieldReader per object and keeps the first problem as a kInvalidData error
// naming the file and the JSON path: a value of the wrong type, an object where a reader left a key unread
// ("expected a key of a <kind>, found an unknown one"), or a check of the caller's (`fail`). Once an error is
// kept, every further call does nothing, so readers need no error checks between steps.
class StrictJsonReader {
 public:
  // `kind` names the file's kind in messages: "study file", "batch manifest".
  StrictJsonReader(std::string file, std::string kind);

  // Calls `read` on `value`, which must be an object; afterwards every key `read` did not ask for is an
  // error.
  void object(const nlohmann::json& value, const std::string& path,
              const std::function<void(JsonFieldReader&)>& read);
  // The same for the object at `key` of `reader`'s object; an absent key is an error when `required`, else
  // skipped.
  void child(JsonFieldReader& reader, const std::string& key, bool required,
             const std::function<void(JsonFieldReader&)>& read);
  // The array at `key` (an empty one when absent); another type is an error.
  nlohmann::json array(JsonFieldReader& reader, const std::string& key);

  // Keeps `message` at `path` unless an error is kept already.
  void fail(const std::string& path, const std::string& message);
  // Keeps `status`'s error unless an error is kept already.
  void keep(const Status& status);

  bool ok() const { return status_.ok(); }
  const Status& status() const { return status_; }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::string kind_;
  Status status_;
};

}  // namespace rigforge
