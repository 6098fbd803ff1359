#include "study_sheets.hpp"

#include <algorithm>
#include <filesystem>
#include <vector>

#include "rigforge/io/character_file.hpp"
#include "rigforge/render/contact_sheet.hpp"

namespace rigforge::study {
namespace {

constexpr int kCellPixels = 160;      // width and height of a sheet's cell
constexpr int kThumbnailWidth = 320;  // pixels

}  // namespace

RgbaImage shrinkImage(const RgbaImage& image, int maxWidth) {
  if (image.width <= maxWidth || maxWidth < 1) return image;
  const int factor = (image.width + maxWidth - 1) / maxWidth;
  RgbaImage small = RgbaImage::filled(image.width / factor, image.height / factor, 0);
  for (int y = 0; y < small.height; ++y) {
    for (int x = 0; x < small.width; ++x) {
      int sum[4] = {0, 0, 0, 0};
      for (int dy = 0; dy < factor; ++dy) {
        for (int dx = 0; dx < factor; ++dx) {
          const std::uint8_t* pixel = image.at(x * factor + dx, y * factor + dy);
          for (int c = 0; c < 4; ++c) sum[c] += pixel[c];
        }
      }
      for (int c = 0; c < 4; ++c) small.at(x, y)[c] = static_cast<std::uint8_t>(sum[c] / (factor * factor));
    }
  }
  return small;
}

Status renderCellSheet(const CellSheet& sheet, const std::string& reportFolder, StudyCellResult& cell) {
  const std::filesystem::path folder(reportFolder);
  Result<Character> output = loadCharacter((folder / cell.output).string());
  if (!output) return output.error();
  std::vector<SheetSubject> subjects;
  if (sheet.source) subjects.push_back({sheet.source, sheet.sourceClip, "source", {}});
  subjects.push_back({&*output, output->clips.empty() ? "" : output->clips.front().name, cell.method, {}});
  ContactSheetOptions options;
  options.frames = sheet.source ? sheet.frames : "";
  options.cellWidth = kCellPixels;
  options.cellHeight = kCellPixels;
  options.columns = sheet.source ? 4 : 1;
  options.samples = 2;
  Result<RgbaImage> image = renderContactSheet(subjects, options);
  if (!image) return image.error();
  const std::string cellFolder = std::filesystem::path(cell.output).parent_path().string();
  if (Status saved = savePng(*image, (folder / cellFolder / "sheet.png").string()); !saved) return saved;
  if (Status saved =
          savePng(shrinkImage(*image, kThumbnailWidth), (folder / cellFolder / "thumb.png").string());
      !saved)
    return saved;
  cell.sheet = cellFolder + "/sheet.png";
  cell.thumbnail = cellFolder + "/thumb.png";
  return {};
}

}  // namespace rigforge::study
