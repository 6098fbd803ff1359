#include <charconv>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli.hpp"
#include "foot_contact_markers.hpp"
#include "import_flags.hpp"
#include "joint_names.hpp"
#include "progress_line.hpp"
#include "rigforge/io/character_file.hpp"
#include "rigforge/render/contact_sheet.hpp"
#include "rigforge/render/headless_context.hpp"
#include "verbs.hpp"

namespace rigforge::cli {

namespace {

struct RenderOptions {
  std::string file;
  std::string clip;
  std::string frames;
  std::string view = "front";
  std::string compare;
  std::string compareClip;
  std::string weights;
  bool contacts = false;
  std::string size = "256x256";
  int columns = 4;
  std::string output;
  ImportFlags import;
};

// Parses "WxH" (cell size in pixels).
Status parseSize(const std::string& text, ContactSheetOptions& sheet) {
  const size_t cross = text.find_first_of("xX");
  const auto number = [](std::string_view field, int& value) {
    const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
    return !field.empty() && error == std::errc() && end == field.data() + field.size();
  };
  if (cross == std::string::npos || !number(std::string_view(text).substr(0, cross), sheet.cellWidth) ||
      !number(std::string_view(text).substr(cross + 1), sheet.cellHeight) || sheet.cellWidth < 16 ||
      sheet.cellHeight < 16 || sheet.cellWidth > 4096 || sheet.cellHeight > 4096) {
    return makeError(ErrorCode::kUsage,
                     "expected a cell size WxH between 16x16 and 4096x4096 pixels, found \"" + text + "\"",
                     {}, "--size");
  }
  return {};
}

Result<Character> load(const std::string& path, const ImportOptions& importOptions) {
  ProgressLine progress("loading " + path);
  return loadCharacter(path, importOptions);
}

Status runRender(const RenderOptions& options) {
  ContactSheetOptions sheet;
  if (Status size = parseSize(options.size, sheet); !size) return size;
  const std::optional<ViewKind> view = parseViewKind(options.view);
  if (!view) {
    return makeError(ErrorCode::kUsage,
                     "expected a view named front, side, top or persp, found \"" + options.view + "\"", {},
                     "--view");
  }
  sheet.view = *view;
  sheet.frames = options.frames;
  sheet.columns = options.columns;
  sheet.weightsJoint = options.weights;
  if (std::filesystem::path(options.output).extension() != ".png") {
    return makeError(ErrorCode::kUsage,
                     "expected an output file ending in .png, found \"" + options.output + "\"", {}, "-o");
  }
  Result<ImportOptions> importOptions = options.import.toOptions();
  if (!importOptions) return importOptions.error();

  Result<Character> character = load(options.file, *importOptions);
  if (!character) return character.error();
  std::optional<Result<Character>> other;
  if (!options.compare.empty()) {
    other.emplace(load(options.compare, *importOptions));
    if (!other->ok()) return other->error();
  }

  if (!options.weights.empty()) {
    if (Status found = requireCharacterJoint(*character, options.weights, "--weights", options.file); !found)
      return found;
    if (other) {
      if (Status found = requireCharacterJoint(**other, options.weights, "--weights", options.compare);
          !found)
        return found;
    }
  }
  Result<std::unique_ptr<HeadlessContext>> context = HeadlessContext::create();
  if (!context) {
    Error error = context.error();
    error.file = options.file;
    error.message = "cannot render without OpenGL: " + error.message;
    return error;
  }
  std::vector<SheetSubject> subjects;
  subjects.push_back({&*character, options.clip, std::filesystem::path(options.file).stem().string(), {}});
  if (other) {
    subjects.push_back(
        {&**other, options.compareClip, std::filesystem::path(options.compare).stem().string(), {}});
  }
  if (options.contacts) {
    for (SheetSubject& subject : subjects) {
      Result<std::vector<JointMarkerSpan>> markers = footContactMarkers(*subject.character, subject.clip);
      if (!markers) return markers.error();
      subject.markers = std::move(*markers);
    }
  }
  Result<RgbaImage> image = [&] {
    ProgressLine progress("rendering " + options.output);
    return renderContactSheet(subjects, sheet);
  }();
  if (!image) return image.error();
  if (Status written = savePng(*image, options.output); !written) return written;
  std::cout << "render: " << options.file << (other ? " beside " + options.compare : std::string()) << " → "
            << options.output << " (" << image->width << "×" << image->height << " px, "
            << toString(sheet.view) << " view"
            << (options.weights.empty() ? std::string() : ", weights of " + options.weights)
            << (options.contacts ? ", planted feet marked" : "") << ")\n";
  return {};
}

}  // namespace

VerbAction addRenderVerb(CLI::App& app) {
  auto options = std::make_shared<RenderOptions>();
  app.add_option("FILE", options->file, "Character or motion file to draw")->required();
  app.add_option("--clip", options->clip, "Clip to play (default: the first)")->type_name("NAME");
  app.add_option(
         "--frames", options->frames,
         "Frames a:b:step, a:b or a, counted from 0 at the clip's rate (default: 12 spread over the clip)")
      ->type_name("A:B:STEP");
  app.add_option("--view", options->view, "Viewpoint: front, side, top or persp (default: front)")
      ->type_name("VIEW");
  app.add_option("--compare", options->compare, "Second file drawn beside each frame at the same time")
      ->type_name("OTHER");
  app.add_option("--compare-clip", options->compareClip, "Clip of the --compare file (default: its first)")
      ->type_name("NAME");
  app.add_option("--weights", options->weights,
                 "Show this joint's skin weights as a heat map (blue 0, red 1); the name may contain ':'")
      ->type_name("JOINT");
  app.add_flag("--contacts", options->contacts,
               "Mark planted feet (left magenta, right green), detected as the retargeter does");
  app.add_option("--size", options->size, "Cell size in pixels (default: 256x256)")->type_name("WxH");
  app.add_option("--columns", options->columns, "Frames per row (default: 4)")->type_name("N");
  app.add_option("-o,--output", options->output, "Contact sheet to write (.png)")
      ->required()
      ->type_name("PNG");
  options->import.addTo(app);
  return [options] { return runRender(*options); };
}

}  // namespace rigforge::cli
