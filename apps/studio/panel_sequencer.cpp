#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <vector>

#include "panels.hpp"
#include "rigforge/editor/ik_edit.hpp"
#include "rigforge/editor/pose_keys.hpp"
#include "studio_actions.hpp"

namespace rigforge::studio {
namespace {

constexpr float kTimelineHeight = 46.0f;  // pixels

// Marks the pixel columns of a `width`-pixel time line that hold a key: the selected joint's keys when a
// joint is selected, else every key of the selected character's shown clip (or of every visible one's).
// Returns the most keys any one track considered has.
int sequencerMarkKeys(const StudioSession& session, const TimelineRange& range,
                      std::vector<std::uint8_t>& columns) {
  int most = 0;
  const editor::Selection& selection = session.document.selection;
  const float length = range.end - range.start;
  const auto mark = [&](const std::vector<float>& times) {
    most = std::max(most, static_cast<int>(times.size()));
    if (columns.empty() || !(length > 0.0f)) return;
    const float scale = static_cast<float>(columns.size() - 1) / length;
    for (float time : times) {
      const long column = std::lround((time - range.start) * scale);
      if (column >= 0 && column < static_cast<long>(columns.size())) columns[column] = 1;
    }
  };
  for (const editor::DocumentCharacter& each : session.document.characters) {
    if (!each.visible || each.clip < 0) continue;
    if (!selection.empty() && selection.character != each.id) continue;
    for (const JointTracks& tracks : each.character.clips[each.clip].tracks) {
      if (selection.joint >= 0 && tracks.joint != selection.joint) continue;
      mark(tracks.translation.times);
      mark(tracks.rotation.times);
      mark(tracks.scale.times);
    }
  }
  return most;
}

void sequencerTimeline(StudioSession& session, const TimelineRange& range) {
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float width = std::max(ImGui::GetContentRegionAvail().x, 10.0f);
  ImGui::InvisibleButton("timeline", ImVec2(width, kTimelineHeight));
  const float length = range.end - range.start;
  if (ImGui::IsItemActive() && length > 0.0f) {
    const float along = std::clamp((ImGui::GetIO().MousePos.x - origin.x) / width, 0.0f, 1.0f);
    session.playback.seek(range.start + along * length, range.start, range.end);
  }
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 end(origin.x + width, origin.y + kTimelineHeight);
  draw->AddRectFilled(origin, end, IM_COL32(34, 36, 40, 255), 3.0f);
  if (!(length > 0.0f)) return;
  const auto xOf = [&](float seconds) { return origin.x + (seconds - range.start) / length * width; };
  // Second marks with labels.
  const int step = length > 60.0f ? 10 : length > 12.0f ? 2 : 1;
  for (int second = static_cast<int>(std::ceil(range.start)); second <= range.end; second += step) {
    const float x = xOf(static_cast<float>(second));
    draw->AddLine(ImVec2(x, origin.y), ImVec2(x, origin.y + 10.0f), IM_COL32(120, 120, 130, 255));
    char label[16];
    std::snprintf(label, sizeof label, "%ds", second);
    draw->AddText(ImVec2(x + 2.0f, origin.y), IM_COL32(150, 150, 160, 255), label);
  }
  std::vector<std::uint8_t> columns(static_cast<size_t>(width), 0);
  sequencerMarkKeys(session, range, columns);
  const float keyTop = origin.y + 26.0f;
  for (size_t column = 0; column < columns.size(); ++column) {
    if (columns[column] == 0) continue;
    const float x = origin.x + static_cast<float>(column);
    draw->AddLine(ImVec2(x, keyTop), ImVec2(x, end.y - 4.0f), IM_COL32(230, 190, 90, 200));
  }
  const float playhead = xOf(session.playback.time);
  draw->AddLine(ImVec2(playhead, origin.y), ImVec2(playhead, end.y), IM_COL32(90, 160, 255, 255), 2.0f);
}

// "Key" and "Delete key" for the selected joint at the playhead: the first keys its shown pose into the
// shown clip (a rest pose gets a "pose" clip), the second removes its keys at that time.
void sequencerKeyButtons(StudioSession& session) {
  const editor::Selection& selection = session.document.selection;
  const editor::DocumentCharacter* character = session.document.find(selection.character);
  const bool joint = character != nullptr && selection.joint >= 0 && !character->character.skeletons.empty();
  ImGui::SameLine();
  ImGui::BeginDisabled(!joint);
  if (ImGui::Button("Key") && joint) {
    const Pose pose = editor::shownPose(*character, session.playback.time);
    submit(session, std::make_unique<editor::SetPoseKeys>(
                        character->id, session.playback.time,
                        std::vector<editor::JointKey>{
                            {selection.joint, pose.local[static_cast<size_t>(selection.joint)]}},
                        "Set key"));
  }
  ImGui::SameLine();
  if (ImGui::Button("Delete key") && joint) {
    submit(session, std::make_unique<editor::DeleteKeys>(character->id, session.playback.time,
                                                         std::vector<int>{selection.joint}));
  }
  ImGui::EndDisabled();
}

}  // namespace

void drawSequencer(StudioSession& session, const PanelRect& rect) {
  ImGui::SetNextWindowPos(ImVec2(rect.x, rect.y));
  ImGui::SetNextWindowSize(ImVec2(rect.width, rect.height));
  ImGui::Begin("Sequencer", nullptr,
               ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse);
  const TimelineRange range = timelineRange(session);
  editor::Playback& playback = session.playback;
  if (range.empty()) {
    ImGui::TextDisabled("No clip shown: open a motion, or pick a clip in the inspector.");
    ImGui::End();
    return;
  }
  if (ImGui::Button("|<")) playback.seek(range.start, range.start, range.end);
  ImGui::SameLine();
  if (ImGui::Button("<")) playback.step(-1, range.fps, range.start, range.end);
  ImGui::SameLine();
  if (ImGui::Button(playback.playing ? "Pause" : "Play", ImVec2(60.0f, 0.0f))) {
    playback.playing = !playback.playing;
    if (playback.playing && playback.time >= range.end && !playback.loop) playback.time = range.start;
  }
  ImGui::SameLine();
  if (ImGui::Button(">")) playback.step(1, range.fps, range.start, range.end);
  ImGui::SameLine();
  if (ImGui::Button(">|")) playback.seek(range.end, range.start, range.end);
  ImGui::SameLine();
  ImGui::Checkbox("Loop", &playback.loop);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(110.0f);
  ImGui::SliderFloat("Speed", &playback.speed, 0.1f, 4.0f, "%.2f×", ImGuiSliderFlags_Logarithmic);
  sequencerKeyButtons(session);
  const int frame = static_cast<int>(std::lround((playback.time - range.start) * range.fps));
  const int frames = static_cast<int>(std::lround((range.end - range.start) * range.fps));
  std::vector<std::uint8_t> noColumns;
  ImGui::Text("frame %d / %d   %.3f s of %.3f s   %.1f fps   %d keys per track", frame, frames, playback.time,
              range.end - range.start, range.fps, sequencerMarkKeys(session, range, noColumns));
  sequencerTimeline(session, range);
  ImGui::End();
}

}  // namespace rigforge::studio
