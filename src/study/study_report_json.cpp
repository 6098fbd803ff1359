// The JSON forms of a study's results (results.json) and of one cell (the runner's cache entry), both ways.
#include <charconv>
#include <cmath>
#include <limits>

#include "rigforge/document/json_document.hpp"
#include "study_report_parts.hpp"

namespace rigforge {

namespace {

using nlohmann::json;

constexpr const char* kResultsKind = "study-results";
constexpr int kResultsVersion = 1;

// A figure as JSON: null when not finite (JSON has no NaN or infinity).
json jsonFigure(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }

// A float as the double with the float's shortest text (0.1f as 0.1, not 0.10000000149011612): a third of
// the size in results.json, and it reads back as the same float.
double shortestDouble(float value) {
  char text[32];
  const std::to_chars_result written = std::to_chars(text, text + sizeof(text), value);
  double out = 0.0;
  std::from_chars(text, written.ptr, out);
  return out;
}

json jsonFigures(const std::vector<float>& values) {
  json array = json::array();
  for (const float value : values)
    array.push_back(std::isfinite(value) ? json(shortestDouble(value)) : json(nullptr));
  return array;
}

Error jsonBadValue(const std::string& file, const std::string& path, const std::string& expected,
                   const json& found) {
  return makeError(ErrorCode::kInvalidData, "expected " + expected + ", found " + found.dump(), file, path);
}

// A number or null (NaN) at `path`.
Result<double> readJsonFigure(const json& value, const std::string& file, const std::string& path) {
  if (value.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (!value.is_number()) return jsonBadValue(file, path, "a number or null", value);
  return value.get<double>();
}

Status readJsonFigures(const json& object, const std::string& key, const std::string& file,
                       const std::string& path, std::vector<float>& out) {
  if (!object.contains(key)) return {};
  const json& array = object.at(key);
  if (!array.is_array()) return jsonBadValue(file, path + "/" + key, "an array of numbers", array);
  for (size_t i = 0; i < array.size(); ++i) {
    Result<double> value = readJsonFigure(array[i], file, path + "/" + key + "/" + std::to_string(i));
    if (!value) return value.error();
    out.push_back(static_cast<float>(*value));
  }
  return {};
}

Result<StudyCurve> readJsonCurve(const json& object, const std::string& file, const std::string& path) {
  if (!object.is_object()) return jsonBadValue(file, path, "a curve object", object);
  JsonFieldReader reader(object, path, file);
  StudyCurve curve;
  curve.key = reader.require<std::string>("key");
  curve.label = reader.get<std::string>("label", "");
  curve.unit = reader.get<std::string>("unit", "");
  if (!reader.status()) return reader.status().error();
  if (Status status = readJsonFigures(object, "times", file, path, curve.times); !status)
    return status.error();
  if (Status status = readJsonFigures(object, "values", file, path, curve.values); !status)
    return status.error();
  if (curve.times.size() != curve.values.size()) {
    return makeError(ErrorCode::kInvalidData,
                     "expected as many values as times, found " + std::to_string(curve.values.size()) +
                         " values and " + std::to_string(curve.times.size()) + " times",
                     file, path);
  }
  return curve;
}

Status readJsonMetrics(const json& object, const std::string& file, const std::string& path,
                       std::map<std::string, double>& metrics) {
  if (!object.contains("metrics")) return {};
  const json& map = object.at("metrics");
  if (!map.is_object()) return jsonBadValue(file, path + "/metrics", "an object of numbers", map);
  for (const auto& [key, value] : map.items()) {
    Result<double> number = readJsonFigure(value, file, path + "/metrics/" + key);
    if (!number) return number.error();
    metrics[key] = *number;
  }
  return {};
}

Result<StudyMetricColumn> readJsonColumn(const json& object, const std::string& file,
                                         const std::string& path) {
  if (!object.is_object()) return jsonBadValue(file, path, "a column object", object);
  JsonFieldReader reader(object, path, file);
  StudyMetricColumn column;
  column.key = reader.require<std::string>("key");
  column.label = reader.get<std::string>("label", column.key);
  column.unit = reader.get<std::string>("unit", "");
  column.lowerIsBetter = reader.get<bool>("lowerIsBetter", true);
  if (!reader.status()) return reader.status().error();
  return column;
}

Status readJsonInfo(const json& object, const std::string& file, const std::string& path,
                    StudyRunInfo& info) {
  if (!object.is_object()) return jsonBadValue(file, path, "an object", object);
  JsonFieldReader reader(object, path, file);
  info.name = reader.get<std::string>("name", "");
  info.description = reader.get<std::string>("description", "");
  info.kind = reader.get<std::string>("kind", "");
  info.studyFile = reader.get<std::string>("studyFile", "");
  info.rigforgeVersion = reader.get<std::string>("rigforgeVersion", "");
  info.started = reader.get<std::string>("started", "");
  info.seconds = reader.get<double>("seconds", 0.0);
  info.jobs = reader.get<int>("jobs", 1);
  info.machine = reader.get<std::map<std::string, std::string>>("machine", {});
  info.settings = reader.get<std::map<std::string, std::string>>("settings", {});
  return reader.status();
}

// One cell at `path` ("" for a cell document of its own, "/cells/3" inside results.json).
Result<StudyCellResult> readJsonCell(const json& object, const std::string& file, const std::string& path) {
  if (!object.is_object()) return jsonBadValue(file, path.empty() ? "/" : path, "a cell object", object);
  JsonFieldReader reader(object, path, file);
  StudyCellResult cell;
  cell.id = reader.require<std::string>("id");
  cell.input = reader.get<std::string>("input", "");
  cell.motion = reader.get<std::string>("motion", "");
  cell.character = reader.get<std::string>("character", "");
  cell.method = reader.require<std::string>("method");
  cell.ok = reader.require<bool>("ok");
  cell.error = reader.get<std::string>("error", "");
  cell.cached = reader.get<bool>("cached", false);
  cell.seconds = reader.get<double>("seconds", 0.0);
  cell.sheet = reader.get<std::string>("sheet", "");
  cell.thumbnail = reader.get<std::string>("thumbnail", "");
  cell.output = reader.get<std::string>("output", "");
  if (!reader.status()) return reader.status().error();
  if (Status status = readJsonMetrics(object, file, path, cell.metrics); !status) return status.error();
  if (object.contains("curves")) {
    const json& curves = object.at("curves");
    if (!curves.is_array()) return jsonBadValue(file, path + "/curves", "an array of curves", curves);
    for (size_t i = 0; i < curves.size(); ++i) {
      Result<StudyCurve> curve = readJsonCurve(curves[i], file, path + "/curves/" + std::to_string(i));
      if (!curve) return curve.error();
      cell.curves.push_back(std::move(*curve));
    }
  }
  return cell;
}

}  // namespace

json toJson(const StudyCellResult& cell) {
  json curves = json::array();
  for (const StudyCurve& curve : cell.curves) {
    curves.push_back({{"key", curve.key},
                      {"label", curve.label},
                      {"unit", curve.unit},
                      {"times", jsonFigures(curve.times)},
                      {"values", jsonFigures(curve.values)}});
  }
  json metrics = json::object();
  for (const auto& [key, value] : cell.metrics) metrics[key] = jsonFigure(value);
  return {{"id", cell.id},
          {"input", cell.input},
          {"motion", cell.motion},
          {"character", cell.character},
          {"method", cell.method},
          {"ok", cell.ok},
          {"error", cell.error},
          {"cached", cell.cached},
          {"seconds", cell.seconds},
          {"metrics", std::move(metrics)},
          {"curves", std::move(curves)},
          {"sheet", cell.sheet},
          {"thumbnail", cell.thumbnail},
          {"output", cell.output}};
}

Result<StudyCellResult> cellResultFromJson(const json& object, const std::string& file) {
  return readJsonCell(object, file, "");
}

json toJson(const StudyResults& results) {
  const StudyRunInfo& info = results.info;
  json columns = json::array();
  for (const StudyMetricColumn& column : results.columns) {
    columns.push_back({{"key", column.key},
                       {"label", column.label},
                       {"unit", column.unit},
                       {"lowerIsBetter", column.lowerIsBetter}});
  }
  json cells = json::array();
  for (const StudyCellResult& cell : results.cells) cells.push_back(toJson(cell));
  return {{"rigforge", kResultsKind},
          {"version", kResultsVersion},
          {"info",
           {{"name", info.name},
            {"description", info.description},
            {"kind", info.kind},
            {"studyFile", info.studyFile},
            {"rigforgeVersion", info.rigforgeVersion},
            {"started", info.started},
            {"seconds", info.seconds},
            {"jobs", info.jobs},
            {"machine", info.machine},
            {"settings", info.settings}}},
          {"columns", std::move(columns)},
          {"primaryMetric", results.primaryMetric},
          {"timeMetric", results.timeMetric},
          {"methods", results.methods},
          {"cells", std::move(cells)}};
}

Result<StudyResults> studyResultsFromJson(const json& object, const std::string& file) {
  if (!object.is_object()) return jsonBadValue(file, "/", "a study-results object", object);
  JsonFieldReader reader(object, "", file);
  const std::string kind = reader.require<std::string>("rigforge");
  const int version = reader.require<int>("version");
  StudyResults results;
  results.primaryMetric = reader.get<std::string>("primaryMetric", "");
  results.timeMetric = reader.get<std::string>("timeMetric", "");
  results.methods = reader.get<std::vector<std::string>>("methods", {});
  if (!reader.status()) return reader.status().error();
  if (kind != kResultsKind)
    return jsonBadValue(file, "/rigforge", std::string("\"") + kResultsKind + "\"", kind);
  if (version < 1 || version > kResultsVersion) {
    return jsonBadValue(file, "/version", "a version from 1 to " + std::to_string(kResultsVersion), version);
  }
  if (object.contains("info")) {
    if (Status status = readJsonInfo(object.at("info"), file, "/info", results.info); !status)
      return status.error();
  }
  if (object.contains("columns")) {
    const json& columns = object.at("columns");
    if (!columns.is_array()) return jsonBadValue(file, "/columns", "an array of columns", columns);
    for (size_t i = 0; i < columns.size(); ++i) {
      Result<StudyMetricColumn> column = readJsonColumn(columns[i], file, "/columns/" + std::to_string(i));
      if (!column) return column.error();
      results.columns.push_back(std::move(*column));
    }
  }
  if (object.contains("cells")) {
    const json& cells = object.at("cells");
    if (!cells.is_array()) return jsonBadValue(file, "/cells", "an array of cells", cells);
    for (size_t i = 0; i < cells.size(); ++i) {
      Result<StudyCellResult> cell = readJsonCell(cells[i], file, "/cells/" + std::to_string(i));
      if (!cell) return cell.error();
      results.cells.push_back(std::move(*cell));
    }
  }
  return results;
}

Result<StudyResults> loadStudyResults(const std::string& path) {
  Result<JsonDocument> document = loadJsonDocument(path, kResultsKind, kResultsVersion);
  if (!document) return document.error();
  return studyResultsFromJson(document->body, path);
}

}  // namespace rigforge
