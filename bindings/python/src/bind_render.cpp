#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "errors.hpp"
#include "names.hpp"
#include "progress.hpp"
#include "render_worker.hpp"
#include "rig_options.hpp"
#include "rigforge/document/atomic_file.hpp"
#include "rigforge/render/camera.hpp"
#include "rigforge/render/contact_sheet.hpp"
#include "rigforge/render/image.hpp"
#include "rigforge/retarget/clip_foot_contacts.hpp"

namespace py = pybind11;

namespace rigforge::python {
namespace {

// ---------------------------------------------------------------------------------------------------------
// Images ↔ numpy.

// The picture as an (H, W, 4) uint8 array owning the pixels (moved, no copy), or (H, W, 3) without alpha.
py::array arrayOf(RgbaImage&& image, bool alpha) {
  const py::ssize_t height = image.height;
  const py::ssize_t width = image.width;
  if (!alpha) {
    py::array_t<std::uint8_t> rgb({height, width, py::ssize_t{3}});
    std::uint8_t* target = rgb.mutable_data();
    const std::uint8_t* source = image.pixels.data();
    for (py::ssize_t i = 0; i < height * width; ++i, source += 4, target += 3) std::copy_n(source, 3, target);
    return rgb;
  }
  auto* pixels = new std::vector<std::uint8_t>(std::move(image.pixels));
  py::capsule owner(pixels, [](void* p) { delete static_cast<std::vector<std::uint8_t>*>(p); });
  return py::array_t<std::uint8_t>({height, width, py::ssize_t{4}},
                                   {width * 4, py::ssize_t{4}, py::ssize_t{1}}, pixels->data(), owner);
}

// An (H, W, 4), (H, W, 3) or (H, W) uint8 array (RGBA, RGB or grey) as an RgbaImage.
RgbaImage imageOf(const py::handle& object) {
  py::array array = py::array::ensure(object);
  if (!array || array.dtype().kind() != 'u' || array.itemsize() != 1) {
    throwUsage("image: expected a uint8 array of shape (H, W, 4), (H, W, 3) or (H, W)" +
               (array ? ", found dtype " + std::string(py::str(array.dtype())) : std::string()));
  }
  const bool grey = array.ndim() == 2;
  if (!(grey || (array.ndim() == 3 && (array.shape(2) == 3 || array.shape(2) == 4))) || array.shape(0) < 1 ||
      array.shape(1) < 1) {
    std::string shape = "(";
    for (py::ssize_t d = 0; d < array.ndim(); ++d)
      shape += (d > 0 ? ", " : "") + std::to_string(array.shape(d));
    throwUsage("image: expected a uint8 array of shape (H, W, 4), (H, W, 3) or (H, W), found " + shape + ")");
  }
  if (array.shape(0) > 65535 || array.shape(1) > 65535)
    throwUsage("image: expected at most 65535 pixels a side");
  auto input = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(array);
  const int channels = grey ? 1 : static_cast<int>(array.shape(2));
  RgbaImage image;
  image.height = static_cast<int>(array.shape(0));
  image.width = static_cast<int>(array.shape(1));
  image.pixels.resize(static_cast<size_t>(image.width) * image.height * 4);
  const std::uint8_t* source = input.data();
  std::uint8_t* target = image.pixels.data();
  for (size_t i = 0; i < static_cast<size_t>(image.width) * image.height;
       ++i, source += channels, target += 4) {
    if (channels == 1) {
      target[0] = target[1] = target[2] = source[0];
      target[3] = 255;
    } else {
      std::copy_n(source, 3, target);
      target[3] = channels == 4 ? source[3] : 255;
    }
  }
  return image;
}

// ---------------------------------------------------------------------------------------------------------
// Contact sheets.

const Vec4 kLeftFootColor(1.0f, 0.25f, 0.75f,
                          1.0f);  // display RGBA: magenta, as `rigforge render --contacts`
const Vec4 kRightFootColor(0.2f, 0.9f, 0.45f, 1.0f);  // display RGBA: green

// The planted-foot spans of a clip as markers, as `rigforge render --contacts` draws them.
Result<std::vector<JointMarkerSpan>> footContactMarkers(const Character& character, const std::string& clip) {
  std::vector<JointMarkerSpan> markers;
  if (character.clips.empty() || character.skeletons.empty()) return markers;
  const int clipIndex = clip.empty() ? 0 : character.findClip(clip);
  if (clipIndex < 0)
    return makeError(ErrorCode::kUsage, "clip: expected a clip named '" + clip + "', found none",
                     character.source.file);
  if (character.clips[static_cast<size_t>(clipIndex)].skeleton != 0) return markers;
  Result<ClipFootContacts> contacts = clipFootContacts(character, clipIndex);
  if (!contacts) return contacts.error();
  const float radius = 0.025f * contacts->height;
  for (const FootContactSpan& span : contacts->spans) {
    markers.push_back({span.joint, span.start, span.end, radius,
                       span.leg == LimbLabel::kLegL ? kLeftFootColor : kRightFootColor});
  }
  return markers;
}

std::string labelOf(const Character& character) {
  if (!character.source.file.empty()) return std::filesystem::path(character.source.file).stem().string();
  return character.name;
}

bool hasJoint(const Character& character, const std::string& joint) {
  for (const Skeleton& skeleton : character.skeletons)
    if (skeleton.findJoint(joint) >= 0) return true;
  return false;
}

struct SheetRequest {
  const Character* character = nullptr;
  std::optional<std::string> clip;
  std::string frames;
  std::string view = "front";
  std::pair<int, int> size{256, 256};
  int columns = 4;
  int samples = 4;
  std::optional<std::string> weights;
  const Character* compare = nullptr;
  std::optional<std::string> compareClip;
  bool contacts = false;
  std::optional<std::string> label;
  std::vector<JointMarkerSpan> markers;
};

// Checks the request and renders it on the render thread. Needs the GIL on entry (checks raise), releases it
// while drawing.
RgbaImage renderSheet(const SheetRequest& request) {
  ContactSheetOptions sheet;
  sheet.view = parseName(request.view, parseViewKind, "view", "front, side, top or persp");
  const auto [width, height] = request.size;
  if (width < 16 || height < 16 || width > 4096 || height > 4096) {
    throwUsage(
        "size: expected a cell size (width, height) between (16, 16) and (4096, 4096) pixels, found (" +
        std::to_string(width) + ", " + std::to_string(height) + ")");
  }
  sheet.cellWidth = width;
  sheet.cellHeight = height;
  if (request.columns < 1 || request.columns > 1000)
    throwUsage("columns: expected 1 to 1000, found " + std::to_string(request.columns));
  sheet.columns = request.columns;
  if (request.samples < 1 || request.samples > 16)
    throwUsage("samples: expected 1 to 16, found " + std::to_string(request.samples));
  sheet.samples = request.samples;
  sheet.frames = request.frames;
  std::vector<SheetSubject> subjects;
  subjects.push_back({request.character, request.clip.value_or(""),
                      request.label.value_or(labelOf(*request.character)), request.markers});
  if (request.compare != nullptr)
    subjects.push_back({request.compare, request.compareClip.value_or(""), labelOf(*request.compare), {}});
  for (const SheetSubject& subject : subjects) {
    check(subject.character->validate());
    if (!subject.clip.empty() && subject.character->findClip(subject.clip) < 0)
      throwUsage("clip: no clip called '" + subject.clip + "'");
  }
  const int firstJoints =
      request.character->skeletons.empty() ? 0 : request.character->skeletons.front().jointCount();
  for (const JointMarkerSpan& marker : request.markers) {
    if (marker.joint < 0 || marker.joint >= firstJoints)
      throwUsage("markers: expected joint indices below " + std::to_string(firstJoints) +
                 " (the first skeleton's), found " + std::to_string(marker.joint));
  }
  if (request.weights) {
    for (const SheetSubject& subject : subjects) {
      if (!hasJoint(*subject.character, *request.weights))
        throwUsage("weights: expected a joint of the character, found '" + *request.weights + "'");
    }
    sheet.weightsJoint = *request.weights;
  }
  Result<RgbaImage> image = withoutGil([&]() -> Result<RgbaImage> {
    if (request.contacts) {
      for (SheetSubject& subject : subjects) {
        Result<std::vector<JointMarkerSpan>> found = footContactMarkers(*subject.character, subject.clip);
        if (!found) return found.error();
        subject.markers.insert(subject.markers.end(), found->begin(), found->end());
      }
    }
    return RenderWorker::instance().run([&] { return renderContactSheet(subjects, sheet); });
  });
  return unwrap(std::move(image));
}

// The small picture of _repr_png_: the first clip's 4 frames from the front, or the rest pose from the front
// and the side, 192 × 192 pixels a cell.
Result<RgbaImage> previewOf(const Character& character) {
  ContactSheetOptions sheet;
  sheet.cellWidth = 192;
  sheet.cellHeight = 192;
  sheet.columns = 4;
  const std::vector<SheetSubject> subjects{{&character, "", labelOf(character), {}}};
  if (!character.clips.empty()) {
    const AnimationClip& clip = character.clips.front();
    const float estimated = clip.estimatedFps();
    const float fps = estimated > 0.0f && std::isfinite(estimated) ? estimated : 30.0f;
    const int last = static_cast<int>(std::floor(clip.duration() * fps + 0.5f));
    const int step = std::max(1, last / 3);
    sheet.frames = "0:" + std::to_string(std::min(last, 3 * step)) + ":" + std::to_string(step);
    return RenderWorker::instance().run([&] { return renderContactSheet(subjects, sheet); });
  }
  return RenderWorker::instance().run([&]() -> Result<RgbaImage> {
    Result<RgbaImage> front = renderContactSheet(subjects, sheet);
    if (!front) return front;
    sheet.view = ViewKind::kSide;
    Result<RgbaImage> side = renderContactSheet(subjects, sheet);
    if (!side) return side;
    RgbaImage both = RgbaImage::filled(front->width + side->width, std::max(front->height, side->height), 0);
    both.paste(*front, 0, 0);
    both.paste(*side, front->width, 0);
    return both;
  });
}

// PNG bytes of `image` (written through savePng to a temporary file and read back).
Result<std::vector<std::uint8_t>> pngBytesOf(const RgbaImage& image) {
  static std::atomic<unsigned> counter{0};
  std::error_code ignored;
  const std::filesystem::path folder = std::filesystem::temp_directory_path(ignored);
  const std::string path = (folder / ("rigforge-preview-" + std::to_string(::getpid()) + "-" +
                                      std::to_string(counter.fetch_add(1)) + ".png"))
                               .string();
  if (Status saved = savePng(image, path); !saved) return saved.error();
  Result<std::vector<std::uint8_t>> bytes = readFileBytes(path);
  std::filesystem::remove(path, ignored);
  return bytes;
}

void bindImages(py::module_& module) {
  module.def(
      "save_png",
      [](const py::object& image, const std::string& path) {
        const RgbaImage picture = imageOf(image);
        check(withoutGil([&] { return savePng(picture, path); }));
      },
      py::arg("image"), py::arg("path"),
      "Writes an image as PNG, atomically (no half-written file on failure): a uint8 array (H, W, 4) RGBA, "
      "(H, W, "
      "3) RGB or (H, W) grey, rows from the top, display (sRGB) values.");
  module.def(
      "load_png",
      [](const std::string& path, bool alpha) {
        Result<RgbaImage> image = withoutGil([&] { return loadPng(path); });
        return arrayOf(unwrap(std::move(image)), alpha);
      },
      py::arg("path"), py::kw_only(), py::arg("alpha") = true,
      "Reads a PNG (or any image stb_image decodes) as a uint8 array (H, W, 4), or (H, W, 3) without alpha.");
}

void bindContactSheets(py::module_& module) {
  py::class_<JointMarkerSpan>(
      module, "JointMarker",
      "A ball drawn on one joint of the first skeleton while the clip's time is within "
      "[start, end] (a planted foot, a pinned hand).")
      .def(py::init([](int joint, float start, float end, float radius, const Vec4& color) {
             if (!std::isfinite(start) || !std::isfinite(end) || start > end)
               throwUsage("JointMarker: expected finite times with start <= end");
             if (!(radius > 0.0f) || !std::isfinite(radius))
               throwUsage("JointMarker: expected a radius > 0 metres");
             if (!color.allFinite()) throwUsage("JointMarker: expected a finite colour");
             return JointMarkerSpan{joint, start, end, radius, color};
           }),
           py::arg("joint"), py::arg("start") = 0.0f, py::arg("end") = 1e30f, py::arg("radius") = 0.03f,
           py::arg("color") = Vec4(1.0f, 0.2f, 0.8f, 1.0f),
           "A marker on joint index `joint` from start to end seconds (clip time), radius metres, display "
           "RGBA in "
           "[0, 1].")
      .def_readonly("joint", &JointMarkerSpan::joint, "int: joint index in the first skeleton")
      .def_readonly("start", &JointMarkerSpan::start, "float: seconds, clip time")
      .def_readonly("end", &JointMarkerSpan::end, "float: seconds, clip time (inclusive)")
      .def_readonly("radius", &JointMarkerSpan::radius, "float: metres")
      .def_readonly("color", &JointMarkerSpan::color, "(4,) float32 display RGBA")
      .def("__repr__", [](const JointMarkerSpan& m) {
        std::ostringstream out;
        out << "JointMarker(joint=" << m.joint << ", start=" << m.start << ", end=" << m.end
            << ", radius=" << m.radius << ", color=[" << m.color.x() << ", " << m.color.y() << ", "
            << m.color.z() << ", " << m.color.w() << "])";
        return out.str();
      });

  module.def(
      "render",
      [](const Character& character, const std::optional<std::string>& clip, const std::string& frames,
         const std::string& view, std::pair<int, int> size, int columns, int samples,
         const std::optional<std::string>& weights,
         const std::optional<std::reference_wrapper<const Character>>& compare,
         const std::optional<std::string>& compareClip, bool contacts,
         const std::optional<std::string>& label, const std::vector<JointMarkerSpan>& markers, bool alpha) {
        SheetRequest request;
        request.character = &character;
        request.clip = clip;
        request.frames = frames;
        request.view = view;
        request.size = size;
        request.columns = columns;
        request.samples = samples;
        request.weights = weights;
        request.compare = compare ? &compare->get() : nullptr;
        request.compareClip = compareClip;
        request.contacts = contacts;
        request.label = label;
        request.markers = markers;
        return arrayOf(renderSheet(request), alpha);
      },
      py::arg("character"), py::kw_only(), py::arg("clip") = py::none(), py::arg("frames") = "",
      py::arg("view") = "front", py::arg("size") = std::pair<int, int>(256, 256), py::arg("columns") = 4,
      py::arg("samples") = 4, py::arg("weights") = py::none(), py::arg("compare") = py::none(),
      py::arg("compare_clip") = py::none(), py::arg("contacts") = false, py::arg("label") = py::none(),
      py::arg("markers") = std::vector<JointMarkerSpan>{}, py::arg("alpha") = true,
      "Renders a contact sheet, like `rigforge render` (headless OpenGL through EGL; Mesa's llvmpipe on a "
      "machine without a GPU): a grid of frames of the clip, each cell labelled with its frame number.\n"
      "clip: clip name, None for the first (the rest pose without clips). frames: 'a:b:step', 'a:b' or 'a', "
      "counted from 0 at the clip's rate ('' for about 12 spread over the clip). view: 'front', 'side', "
      "'top' or "
      "'persp'. size: (width, height) of a cell in pixels. columns: frames per row. samples: multisampling.\n"
      "weights: a joint name whose skin weights colour the meshes (blue 0, red 1). compare: a second "
      "Character "
      "drawn beside each frame (compare_clip: its clip). contacts: mark planted feet (left magenta, right "
      "green). label: the text of each cell (default the file's stem). markers: list[JointMarker].\n"
      "Returns a uint8 array (H, W, 4) RGBA, rows from the top, or (H, W, 3) with alpha=False.");

  module.def(
      "foot_contact_markers",
      [](const Character& character, const std::optional<std::string>& clip) {
        Result<std::vector<JointMarkerSpan>> markers =
            withoutGil([&] { return footContactMarkers(character, clip.value_or("")); });
        return unwrap(std::move(markers));
      },
      py::arg("character"), py::arg("clip") = py::none(),
      "The planted-foot spans of a clip (None: the first) as JointMarker objects, as render(contacts=True) "
      "draws "
      "them: list[JointMarker] (empty without clips or legs).");

  module.def(
      "opengl_description",
      [] {
        Result<std::string> text = withoutGil([] { return RenderWorker::instance().description(); });
        return unwrap(std::move(text));
      },
      "GL_RENDERER and GL_VERSION of the headless context rendering uses, e.g. 'llvmpipe (LLVM 15.0.6, 256 "
      "bits), "
      "4.5 (Core Profile) Mesa 22.3.6'; UnsupportedError without a usable EGL/OpenGL driver.");
}

void bindCharacterPreview() {
  py::handle type = py::type::of<Character>();
  const auto reprPng = [](const Character& character) -> std::optional<py::bytes> {
    if (character.meshes.empty() && character.skeletons.empty()) return std::nullopt;
    if (!character.validate()) return std::nullopt;
    Result<std::vector<std::uint8_t>> png = withoutGil([&]() -> Result<std::vector<std::uint8_t>> {
      Result<RgbaImage> image = previewOf(character);
      if (!image) return image.error();
      return pngBytesOf(*image);
    });
    if (!png) return std::nullopt;  // no OpenGL here: Jupyter falls back to the text repr
    return py::bytes(reinterpret_cast<const char*>(png->data()), png->size());
  };
  py::setattr(
      type, "_repr_png_",
      py::cpp_function(reprPng, py::is_method(type), py::name("_repr_png_"),
                       "PNG bytes of a small contact sheet (the first clip's 4 frames from the front, or "
                       "the rest pose from the front and the side), for Jupyter; None when nothing can be "
                       "drawn or there is no OpenGL."));
}

}  // namespace

void bindRender(py::module_& module) {
  bindImages(module);
  bindContactSheets(module);
  bindCharacterPreview();
}

}  // namespace rigforge::python
