#include "rigforge/study/study_report.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "rigforge/document/atomic_file.hpp"
#include "rigforge/rig/subprocess.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

namespace fs = std::filesystem;

// A PNG of `width` × `height` RGB pixels from `pixel(x, y, rgb)`, compressed with stored deflate blocks (no
// zlib needed): enough for the report's thumbnails.
std::string pngBytes(int width, int height, const std::function<void(int, int, unsigned char*)>& pixel) {
  auto crc32 = [](const std::string& bytes) {
    std::uint32_t crc = 0xffffffffu;
    for (const unsigned char byte : bytes) {
      crc ^= byte;
      for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    return crc ^ 0xffffffffu;
  };
  auto bigEndian = [](std::uint32_t value) {
    return std::string{static_cast<char>(value >> 24), static_cast<char>(value >> 16),
                       static_cast<char>(value >> 8), static_cast<char>(value)};
  };
  auto chunk = [&](const std::string& type, const std::string& data) {
    return bigEndian(static_cast<std::uint32_t>(data.size())) + type + data + bigEndian(crc32(type + data));
  };
  std::string raw;
  for (int y = 0; y < height; ++y) {
    raw += '\0';  // filter: none
    for (int x = 0; x < width; ++x) {
      unsigned char rgb[3];
      pixel(x, y, rgb);
      raw.append(reinterpret_cast<const char*>(rgb), 3);
    }
  }
  std::string zlib = "\x78\x01";
  std::uint32_t a = 1, b = 0;
  for (const unsigned char byte : raw) {
    a = (a + byte) % 65521;
    b = (b + a) % 65521;
  }
  for (size_t at = 0; at < raw.size(); at += 65535) {
    const size_t length = std::min<size_t>(65535, raw.size() - at);
    zlib += static_cast<char>(at + length == raw.size() ? 1 : 0);
    zlib += static_cast<char>(length & 255);
    zlib += static_cast<char>(length >> 8);
    zlib += static_cast<char>(~length & 255);
    zlib += static_cast<char>((~length >> 8) & 255);
    zlib += raw.substr(at, length);
  }
  zlib += bigEndian((b << 16) | a);
  const std::string header = bigEndian(width) + bigEndian(height) + std::string("\x08\x02\x00\x00\x00", 5);
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", header) + chunk("IDAT", zlib) +
         chunk("IEND", "");
}

// A picture standing in for a cell's contact sheet: a tinted gradient with a band that moves with `seed`.
std::string sheetPng(int width, int height, int seed) {
  const unsigned char tints[][3] = {{78, 121, 167}, {242, 142, 43}, {89, 161, 79}, {225, 87, 89}};
  const unsigned char* tint = tints[seed % 4];
  return pngBytes(width, height, [&](int x, int y, unsigned char* rgb) {
    const bool band = std::abs((x + seed * 7) % width - y * width / height) < width / 10;
    for (int c = 0; c < 3; ++c) {
      const int shade = 235 - 60 * y / height;
      rgb[c] = static_cast<unsigned char>(band ? tint[c] : shade);
    }
  });
}

void writeFile(const std::string& path, const std::string& bytes) {
  fs::create_directories(fs::path(path).parent_path());
  ASSERT_TRUE(writeFileAtomically(path, bytes).ok()) << path;
}

// 3 methods × 4 inputs with one failed cell, per-frame curves, and contact sheets, thumbnails and output
// files for the cells that ran, written under `folder`. Names carry commas, quotes and non-ASCII text to
// exercise the CSV quoting and the HTML escaping.
StudyResults makeResults(const std::string& folder) {
  StudyResults results;
  results.info.name = "IK solvers as the retarget cleanup";
  results.info.description =
      "Every IK solver with its default settings, and CCD with a tuned set, as the cleanup step of "
      "retargeting two "
      "CMU motions onto two characters. <Escaped> & checked.";
  results.info.kind = "retarget";
  results.info.studyFile = "data/studies/ik-solvers.json";
  results.info.rigforgeVersion = "0.1.0";
  results.info.started = "2025-01-02T03:04:05Z";
  results.info.seconds = 42.5;
  results.info.jobs = 2;
  results.info.machine = {{"cpu", "Test CPU @ 2.0 GHz"}, {"cores", "2"}, {"os", "Debian 12"}};
  results.info.settings = {{"seeds", "1–8"}, {"frames", "60 at 30 fps"}};
  results.columns = {{"effectorErrorCm", "effector error", "cm", true},
                     {"footSlidingCm", "foot sliding", "cm per contact frame", true},
                     {"contactsKeptPercent", "contacts kept", "%", false},
                     {"msPerFrame", "time per frame", "ms", true}};
  results.primaryMetric = "effectorErrorCm";
  results.timeMetric = "msPerFrame";
  results.methods = {"dls", "fabrik", "ccd, tuned"};
  const std::vector<std::string> inputs = {"01_01 → HUMAN", "02_01 → HUMAN", "01_01 → mrfixit",
                                           "02_01 \"slow\" → mrfixit"};
  for (size_t i = 0; i < inputs.size(); ++i) {
    for (size_t m = 0; m < results.methods.size(); ++m) {
      StudyCellResult cell;
      char id[17];
      std::snprintf(id, sizeof(id), "%016zx", 0xabc000 + i * 16 + m);
      cell.id = id;
      cell.input = inputs[i];
      cell.motion = i % 2 == 0 ? "01_01" : "02_01";
      cell.character = i < 2 ? "HUMAN" : "mrfixit";
      cell.method = results.methods[m];
      cell.seconds = 0.25 + 0.1 * static_cast<double>(i + m) + 1e-9;
      cell.cached = (i + m) % 3 == 0;
      if (i == 2 && m == 1) {
        cell.ok = false;
        cell.error = "solver diverged at frame 12, joint \"LeftFoot\"\nsecond line of the error";
        results.cells.push_back(cell);
        continue;
      }
      cell.ok = true;
      const double scale = 1.0 + 0.4 * static_cast<double>(m) + 0.15 * static_cast<double>(i);
      cell.metrics["effectorErrorCm"] = 0.8 * scale + 0.01 * static_cast<double>(i);
      cell.metrics["footSlidingCm"] = 0.1 + 0.05 * static_cast<double>(m * m) + 0.02 * static_cast<double>(i);
      cell.metrics["contactsKeptPercent"] = 97.0 - 3.0 * static_cast<double>(m) - static_cast<double>(i);
      cell.metrics["msPerFrame"] =
          0.3 * std::pow(3.0, static_cast<double>(m)) * (1.0 + 0.1 * static_cast<double>(i));
      StudyCurve error{"effectorErrorCm", "effector error", "cm", {}, {}};
      StudyCurve divergence{"divergenceDeg", "joint-angle divergence", "degrees", {}, {}};
      for (int f = 0; f < 60; ++f) {
        const float t = static_cast<float>(f) / 30.0f;
        error.times.push_back(t);
        error.values.push_back(
            static_cast<float>(scale * (0.6 + 0.4 * std::sin(3.0 * t + static_cast<double>(m)))));
        divergence.times.push_back(t);
        divergence.values.push_back(
            static_cast<float>(2.0 * scale + std::cos(2.0 * t) * static_cast<double>(m)));
      }
      cell.curves = {error, divergence};
      const std::string cellFolder = "cells/" + cell.id;
      cell.sheet = cellFolder + "/sheet.png";
      cell.thumbnail = cellFolder + "/sheet thumbnail.png";  // a space, percent-encoded in the link
      cell.output = cellFolder + "/result.glb";
      writeFile(folder + "/" + cell.sheet, sheetPng(320, 180, static_cast<int>(i * 3 + m)));
      writeFile(folder + "/" + cell.thumbnail, sheetPng(80, 45, static_cast<int>(i * 3 + m)));
      writeFile(folder + "/" + cell.output, "glTF stand-in");
      results.cells.push_back(cell);
    }
  }
  results.cells[0].metrics.erase("contactsKeptPercent");  // a figure that does not apply to one cell
  return results;
}

// RFC 4180 records of `text` (quoted fields may hold commas, quotes and line breaks).
std::vector<std::vector<std::string>> parseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows(1, std::vector<std::string>(1));
  bool quoted = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        rows.back().back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        rows.back().back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      rows.back().emplace_back();
    } else if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
      rows.emplace_back(1);
      ++i;
    } else {
      rows.back().back() += c;
    }
  }
  if (rows.back().size() == 1 && rows.back()[0].empty()) rows.pop_back();
  return rows;
}

std::string readText(const std::string& path) {
  Result<std::string> text = readFileText(path);
  EXPECT_TRUE(text.ok()) << path;
  return text.ok() ? *text : std::string();
}

void expectSameFigure(double a, double b, const std::string& what) {
  if (std::isnan(a)) {
    EXPECT_TRUE(std::isnan(b)) << what;
  } else {
    EXPECT_EQ(a, b) << what;
  }
}

void expectSameCell(const StudyCellResult& a, const StudyCellResult& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.input, b.input);
  EXPECT_EQ(a.motion, b.motion);
  EXPECT_EQ(a.character, b.character);
  EXPECT_EQ(a.method, b.method);
  EXPECT_EQ(a.ok, b.ok);
  EXPECT_EQ(a.error, b.error);
  EXPECT_EQ(a.cached, b.cached);
  EXPECT_EQ(a.seconds, b.seconds);
  ASSERT_EQ(a.metrics.size(), b.metrics.size()) << a.id;
  for (const auto& [key, value] : a.metrics) {
    ASSERT_TRUE(b.metrics.count(key)) << key;
    expectSameFigure(value, b.metrics.at(key), a.id + " " + key);
  }
  ASSERT_EQ(a.curves.size(), b.curves.size());
  for (size_t c = 0; c < a.curves.size(); ++c) {
    EXPECT_EQ(a.curves[c].key, b.curves[c].key);
    EXPECT_EQ(a.curves[c].label, b.curves[c].label);
    EXPECT_EQ(a.curves[c].unit, b.curves[c].unit);
    EXPECT_EQ(a.curves[c].times, b.curves[c].times);
    ASSERT_EQ(a.curves[c].values.size(), b.curves[c].values.size());
    for (size_t v = 0; v < a.curves[c].values.size(); ++v)
      expectSameFigure(a.curves[c].values[v], b.curves[c].values[v], a.id + " curve value");
  }
  EXPECT_EQ(a.sheet, b.sheet);
  EXPECT_EQ(a.thumbnail, b.thumbnail);
  EXPECT_EQ(a.output, b.output);
}

// The report folder of makeResults, written once per test that needs it.
std::string writeReport(const std::string& testName, StudyResults* resultsOut = nullptr) {
  const std::string folder = testing::outputDir(testName);
  const StudyResults results = makeResults(folder);
  const Status status = writeStudyReport(results, folder, StudyReportOptions{});
  EXPECT_TRUE(status.ok()) << status.error().toString();
  if (resultsOut) *resultsOut = results;
  return folder;
}

TEST(StudyReport, CsvHasOneQuotedRowPerCell) {
  StudyResults results;
  const std::string folder = writeReport("study_report_csv", &results);
  const std::string text = readText(folder + "/results.csv");
  const std::vector<std::vector<std::string>> rows = parseCsv(text);
  ASSERT_EQ(rows.size(), results.cells.size() + 1);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"id", "input", "motion", "character", "method", "ok", "error",
                                               "cached", "seconds", "effectorErrorCm", "footSlidingCm",
                                               "contactsKeptPercent", "msPerFrame"}));
  for (size_t i = 0; i < results.cells.size(); ++i) {
    const StudyCellResult& cell = results.cells[i];
    const std::vector<std::string>& row = rows[i + 1];
    ASSERT_EQ(row.size(), rows[0].size()) << i;
    EXPECT_EQ(row[0], cell.id);
    EXPECT_EQ(row[1], cell.input);
    EXPECT_EQ(row[4], cell.method);
    EXPECT_EQ(row[5], cell.ok ? "true" : "false");
    EXPECT_EQ(row[6], cell.error);
    EXPECT_EQ(std::stod(row[8]), cell.seconds) << "seconds read back exactly";
    for (size_t c = 0; c < results.columns.size(); ++c) {
      const auto found = cell.metrics.find(results.columns[c].key);
      if (found == cell.metrics.end()) {
        EXPECT_EQ(row[9 + c], "") << cell.id << " " << results.columns[c].key;
      } else {
        EXPECT_EQ(std::stod(row[9 + c]), found->second) << cell.id << " " << results.columns[c].key;
      }
    }
  }
  // The raw text quotes exactly the fields that need it.
  EXPECT_NE(text.find(",\"ccd, tuned\","), std::string::npos);
  EXPECT_NE(text.find(",\"02_01 \"\"slow\"\" → mrfixit\","), std::string::npos);
  EXPECT_NE(text.find("\"solver diverged at frame 12, joint \"\"LeftFoot\"\"\nsecond line of the error\""),
            std::string::npos);
  EXPECT_NE(text.find(",01_01 → HUMAN,01_01,HUMAN,dls,true,,"), std::string::npos);
}

TEST(StudyReport, JsonRoundTripsEveryCellAndTheWholeStudy) {
  StudyResults results;
  const std::string folder = writeReport("study_report_json", &results);
  const StudyResults original = results;
  results.cells[1].metrics["footSlidingCm"] = NAN;  // written as null, read back as NaN
  results.cells[1].curves[0].values[3] = INFINITY;
  for (const StudyCellResult& cell : results.cells) {
    Result<StudyCellResult> back = cellResultFromJson(toJson(cell));
    ASSERT_TRUE(back.ok()) << back.error().toString();
    StudyCellResult expected = cell;
    for (StudyCurve& curve : expected.curves)
      for (float& value : curve.values)
        if (!std::isfinite(value)) value = NAN;
    expectSameCell(expected, *back);
  }
  EXPECT_TRUE(toJson(results.cells[1])["metrics"]["footSlidingCm"].is_null());

  Result<StudyResults> loaded = loadStudyResults(folder + "/results.json");
  ASSERT_TRUE(loaded.ok()) << loaded.error().toString();
  EXPECT_EQ(loaded->info.name, original.info.name);
  EXPECT_EQ(loaded->info.description, original.info.description);
  EXPECT_EQ(loaded->info.started, original.info.started);
  EXPECT_EQ(loaded->info.seconds, original.info.seconds);
  EXPECT_EQ(loaded->info.jobs, original.info.jobs);
  EXPECT_EQ(loaded->info.machine, original.info.machine);
  EXPECT_EQ(loaded->info.settings, original.info.settings);
  ASSERT_EQ(loaded->columns.size(), original.columns.size());
  EXPECT_EQ(loaded->columns[2].label, "contacts kept");
  EXPECT_FALSE(loaded->columns[2].lowerIsBetter);
  EXPECT_EQ(loaded->primaryMetric, original.primaryMetric);
  EXPECT_EQ(loaded->timeMetric, original.timeMetric);
  EXPECT_EQ(loaded->methods, original.methods);
  ASSERT_EQ(loaded->cells.size(), original.cells.size());
  for (size_t i = 0; i < original.cells.size(); ++i) expectSameCell(original.cells[i], loaded->cells[i]);
}

TEST(StudyReport, JsonReadersNameThePlaceOfAProblem) {
  Result<StudyCellResult> noMethod = cellResultFromJson({{"id", "0123"}, {"ok", true}}, "cell.json");
  ASSERT_FALSE(noMethod.ok());
  EXPECT_EQ(noMethod.error().location, "/method");
  EXPECT_EQ(noMethod.error().file, "cell.json");

  StudyCellResult cell;
  cell.id = "0123";
  cell.method = "dls";
  cell.ok = true;
  nlohmann::json badCurve = toJson(cell);
  badCurve["curves"] = {{{"key", "k"}, {"times", {0.0, 1.0}}, {"values", {1.0, "x"}}}};
  Result<StudyCellResult> curve = cellResultFromJson(badCurve);
  ASSERT_FALSE(curve.ok());
  EXPECT_EQ(curve.error().location, "/curves/0/values/1");

  nlohmann::json study = toJson(StudyResults{});
  study["cells"] = {{{"id", "1"}, {"method", "dls"}, {"ok", "yes"}}};
  Result<StudyResults> wrongType = studyResultsFromJson(study, "results.json");
  ASSERT_FALSE(wrongType.ok());
  EXPECT_EQ(wrongType.error().location, "/cells/0/ok");

  study = toJson(StudyResults{});
  study["version"] = 2;
  EXPECT_FALSE(studyResultsFromJson(study).ok());
}

TEST(StudyReport, HtmlIsSelfContained) {
  StudyResults results;
  const std::string folder = writeReport("study_report_html", &results);
  const std::string html = readText(folder + "/index.html");
  const std::string scripts = studyReportScriptsDir({});
  for (const char* build :
       {"vega/build/vega.min.js", "vega-lite/build/vega-lite.min.js", "vega-embed/build/vega-embed.min.js"}) {
    const std::string script = readText(scripts + "/" + build);
    ASSERT_GT(script.size(), 1000u) << build;
    EXPECT_NE(html.find(script.substr(0, 2000)), std::string::npos) << build << " is inlined";
  }
  for (const char* package :
       {"data-package=\"vega@5.", "data-package=\"vega-lite@5.", "data-package=\"vega-embed@6."})
    EXPECT_NE(html.find(package), std::string::npos) << package;
  EXPECT_EQ(html.find("<script src"), std::string::npos);
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  for (const char* id :
       {"id=\"report-status\"", "id=\"chart-scatter\"", "id=\"chart-curve-1\"", "id=\"chart-curve-2\"",
        "id=\"chart-distributions\"", "id=\"summary-table\"", "id=\"cells-table\""})
    EXPECT_NE(html.find(id), std::string::npos) << id;
  EXPECT_NE(html.find("solver diverged at frame 12, joint &quot;LeftFoot&quot;"), std::string::npos);
  EXPECT_NE(html.find("&lt;Escaped&gt; &amp; checked."), std::string::npos);
  const StudyCellResult& first = results.cells[0];
  EXPECT_NE(html.find("<a href=\"cells/" + first.id + "/sheet.png\"><img src=\"cells/" + first.id +
                      "/sheet%20thumbnail.png\""),
            std::string::npos);
  EXPECT_NE(html.find("href=\"cells/" + first.id + "/result.glb\">GLB</a>"), std::string::npos);
  // The failed cell links nothing: it has no files.
  EXPECT_EQ(html.find("cells/" + results.cells[7].id + "/"), std::string::npos);
  EXPECT_TRUE(fs::exists(folder + "/results.csv"));
  EXPECT_TRUE(fs::exists(folder + "/results.json"));
}

TEST(StudyReport, MissingScriptsAreAClearErrorAndWriteNothing) {
  const std::string root = testing::outputDir("study_report_no_scripts");
  StudyReportOptions options;
  options.scriptsDir = root + "/no-node-modules";
  const Status check = checkStudyReportScripts(options);
  ASSERT_FALSE(check.ok());
  EXPECT_EQ(check.error().code, ErrorCode::kIo);
  EXPECT_NE(check.error().toString().find(options.scriptsDir), std::string::npos);
  EXPECT_NE(check.error().toString().find("scripts/setup.sh"), std::string::npos);

  const std::string folder = root + "/report";
  const Status written = writeStudyReport(makeResults(root + "/cells"), folder, options);
  ASSERT_FALSE(written.ok());
  EXPECT_EQ(written.error().toString(), check.error().toString());
  EXPECT_FALSE(fs::exists(folder));

  // Another major version of a package (vega 6 has no browser build of this shape) is refused by name.
  writeFile(options.scriptsDir + "/vega/package.json", R"({"name": "vega", "version": "6.1.0"})");
  const Status wrongVersion = checkStudyReportScripts(options);
  ASSERT_FALSE(wrongVersion.ok());
  EXPECT_EQ(wrongVersion.error().code, ErrorCode::kUnsupported);
  EXPECT_NE(wrongVersion.error().message.find("vega is version 6.1.0, expected 5.x"), std::string::npos);
}

TEST(StudyReport, UnknownPrimaryMetricIsRefused) {
  StudyResults results;
  results.columns = {{"a", "a", "", true}};
  results.primaryMetric = "b";
  const std::string folder = testing::outputDir("study_report_bad_primary") + "/report";
  const Status status = writeStudyReport(results, folder, {});
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().code, ErrorCode::kInvalidData);
  EXPECT_FALSE(fs::exists(folder));
}

// Runs scripts/check-report-in-chromium.py on `folder`; the checker's output goes to `log`.
Result<SubprocessOutcome> runChecker(const std::string& folder, const std::string& log,
                                     const std::string& screenshot = {}) {
  SubprocessSpec spec;
  spec.arguments = {"/usr/bin/python3", testing::sourcePath("scripts/check-report-in-chromium.py"), folder};
  if (!screenshot.empty()) spec.arguments.insert(spec.arguments.end(), {"--screenshot", screenshot});
  spec.timeoutSeconds = 300.0;
  spec.stdoutPath = log;
  spec.stderrPath = log + ".stderr";
  return runSubprocess(spec);
}

bool haveChromium() {
  return fs::exists("/usr/bin/python3") &&
         (fs::exists("/usr/bin/chromium") || fs::exists("/usr/bin/chromium-browser"));
}

TEST(StudyReportInChromium, DrawsEveryChartWithNoConsoleMessage) {
  if (!haveChromium()) GTEST_SKIP() << "needs /usr/bin/python3 and Debian's chromium (scripts/setup.sh)";
  const std::string folder = writeReport("study_report_chromium");
  const std::string log = folder + "/../study_report_chromium.log";
  Result<SubprocessOutcome> outcome = runChecker(folder, log, folder + "/../study_report_chromium.png");
  ASSERT_TRUE(outcome.ok()) << outcome.error().toString();
  EXPECT_FALSE(outcome->timedOut);
  EXPECT_EQ(outcome->exitCode, 0) << readText(log) << readText(log + ".stderr");
  EXPECT_NE(readText(log).find("4 charts drawn"), std::string::npos) << readText(log);
}

TEST(StudyReportInChromium, ABrokenChartFailsTheCheck) {
  if (!haveChromium()) GTEST_SKIP() << "needs /usr/bin/python3 and Debian's chromium (scripts/setup.sh)";
  StudyResults results;
  const std::string folder = writeReport("study_report_chromium_broken", &results);
  std::string html = readText(folder + "/index.html");
  const size_t mark = html.find("\"type\":\"boxplot\"");
  ASSERT_NE(mark, std::string::npos);
  html.replace(mark, 16, "\"type\":\"no-such-mark\"");
  fs::remove(folder + "/" + results.cells[0].sheet);  // and a link that no longer resolves
  ASSERT_TRUE(writeFileAtomically(folder + "/index.html", html).ok());
  const std::string log = folder + "/../study_report_chromium_broken.log";
  Result<SubprocessOutcome> outcome = runChecker(folder, log);
  ASSERT_TRUE(outcome.ok()) << outcome.error().toString();
  EXPECT_EQ(outcome->exitCode, 1) << readText(log) << readText(log + ".stderr");
  const std::string report = readText(log);
  EXPECT_NE(report.find("chart chart-distributions failed"), std::string::npos) << report;
  EXPECT_NE(report.find("3 of 4 charts drawn"), std::string::npos) << report;
  EXPECT_NE(report.find("sheet.png\"> names no file"), std::string::npos) << report;
}

}  // namespace
}  // namespace rigforge
