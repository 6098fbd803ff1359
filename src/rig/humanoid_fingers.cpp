#include "humanoid_fingers.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <sstream>

namespace rigforge {
namespace {

// Shares of the hand's length (wrist to extremity) unless said otherwise.
constexpr float kBehindWrist = 0.15f;   // the surface this far behind the wrist's plane starts the distances
constexpr float kHandReach = 0.9f;      // the hand's surface lies within this of its middle
constexpr float kFingerApart = 0.08f;   // the least a finger stays apart from the rest of the surface
constexpr float kShortestHand = 0.02f;  // fraction of the height: no fingers are looked for on a shorter hand
// A finger's knuckle lies behind its web by this share of the web-to-end length, index to pinky (the webs lie
// on a line across the palm, about a third of the way along the index and middle fingers' proximal
// phalanges, while the ring and pinky knuckles sit further back); its second and third joints at these
// shares of knuckle to end (proximal, middle and distal phalanges of about 45, 30 and 25 %).
constexpr std::array<float, 4> kKnuckleBehindWeb{0.28f, 0.28f, 0.4f, 0.55f};
constexpr std::array<float, 2> kFingerJointShares{0.45f, 0.75f};
// The thumb, from the base of its metacarpal to the end inside its tip, is this many times as long as the
// middle finger from knuckle to end, with its second joint (the knuckle) and third at these shares of that
// length (anatomical tables: metacarpal, proximal and distal phalanx of about 45, 31 and 24 %). Its web says
// little: a thumb held against the index finger parts from it near the tip.
constexpr float kThumbToMiddle = 1.35f;
constexpr std::array<float, 2> kThumbJointShares{0.45f, 0.76f};
constexpr int kBins = 8;  // cross-sections along a finger, from its web to its tip

constexpr int kUnlabelled = -1;
constexpr int kPalm = -2;

// The hand's surface as a graph of the mesh's vertices near the hand and their edges, with each vertex's
// geodesic distance along the edges from the wrist's cross-section (infinite where it cannot be reached:
// surfaces near the hand that are not joined to it there, such as a thigh).
struct HandSurface {
  std::vector<std::uint32_t> vertices;  // mesh vertex of each graph vertex
  std::vector<int> offsets;             // #vertices + 1 into neighbours
  std::vector<int> neighbours;          // graph vertices
  std::vector<float> distance;          // metres along the surface from the wrist's section
};

HandSurface handSurface(std::span<const Vec3> positions, std::span<const std::uint32_t> indices,
                        const Vec3& wrist, const Vec3& axis, float handLength) {
  HandSurface surface;
  const Vec3 middle = wrist + 0.5f * handLength * axis;
  std::vector<int> local(positions.size(), -1);
  for (size_t v = 0; v < positions.size(); ++v) {
    const Vec3& p = positions[v];
    if ((p - wrist).dot(axis) < -kBehindWrist * handLength || (p - middle).norm() > kHandReach * handLength)
      continue;
    local[v] = static_cast<int>(surface.vertices.size());
    surface.vertices.push_back(static_cast<std::uint32_t>(v));
  }
  std::vector<std::pair<int, int>> edges;
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    std::array<int, 3> corner{};
    bool inside = true;
    for (size_t k = 0; k < 3; ++k) {
      const std::uint32_t v = indices[t + k];
      corner[k] = v < positions.size() ? local[v] : -1;
      inside = inside && corner[k] >= 0;
    }
    if (!inside) continue;
    for (size_t k = 0; k < 3; ++k) {
      edges.emplace_back(corner[k], corner[(k + 1) % 3]);
      edges.emplace_back(corner[(k + 1) % 3], corner[k]);
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  const size_t count = surface.vertices.size();
  surface.offsets.assign(count + 1, 0);
  for (const auto& [from, to] : edges) ++surface.offsets[static_cast<size_t>(from) + 1];
  std::partial_sum(surface.offsets.begin(), surface.offsets.end(), surface.offsets.begin());
  surface.neighbours.reserve(edges.size());
  for (const auto& edge : edges) surface.neighbours.push_back(edge.second);

  surface.distance.assign(count, std::numeric_limits<float>::infinity());
  using Entry = std::pair<float, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  for (size_t v = 0; v < count; ++v) {
    if ((positions[surface.vertices[v]] - wrist).dot(axis) > 0.0f) continue;
    surface.distance[v] = 0.0f;
    queue.emplace(0.0f, static_cast<int>(v));
  }
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > surface.distance[static_cast<size_t>(v)]) continue;
    const Vec3& p = positions[surface.vertices[static_cast<size_t>(v)]];
    for (int e = surface.offsets[static_cast<size_t>(v)]; e < surface.offsets[static_cast<size_t>(v) + 1];
         ++e) {
      const int n = surface.neighbours[static_cast<size_t>(e)];
      const float through = d + (positions[surface.vertices[static_cast<size_t>(n)]] - p).norm();
      if (through < surface.distance[static_cast<size_t>(n)]) {
        surface.distance[static_cast<size_t>(n)] = through;
        queue.emplace(through, n);
      }
    }
  }
  return surface;
}

// The pieces of the surface that stay apart from the rest, found by sweeping the distance down from the tips
// and joining each vertex to the pieces of its swept neighbours (a union-find): a piece is born at a tip and
// is a finger once it meets another piece after staying apart for at least `apart` metres; a shorter piece
// (a bump) is merged into the one it meets. Each vertex is labelled with the finger it was swept into, or
// kPalm once its piece held more than one finger.
struct FingerPieces {
  std::vector<int> label;    // per graph vertex: a finger's id (its tip), kPalm or kUnlabelled
  std::vector<int> fingers;  // the fingers' ids
  std::vector<float> web;    // per id: the distance at which the finger met the rest, metres
};

FingerPieces fingerPieces(const HandSurface& surface, float apart) {
  const size_t count = surface.vertices.size();
  std::vector<int> order;
  for (size_t v = 0; v < count; ++v)
    if (std::isfinite(surface.distance[v])) order.push_back(static_cast<int>(v));
  std::sort(order.begin(), order.end(), [&surface](int a, int b) {
    return surface.distance[static_cast<size_t>(a)] > surface.distance[static_cast<size_t>(b)];
  });
  std::vector<int> parent(count, -1), alias(count, kUnlabelled);
  std::vector<float> tip(count, 0.0f);
  std::vector<char> single(count, 0);
  FingerPieces pieces;
  pieces.label.assign(count, kUnlabelled);
  pieces.web.assign(count, -1.0f);
  const auto find = [&parent](int v) {
    int root = v;
    while (parent[static_cast<size_t>(root)] != root) root = parent[static_cast<size_t>(root)];
    while (parent[static_cast<size_t>(v)] != root) {
      const int next = parent[static_cast<size_t>(v)];
      parent[static_cast<size_t>(v)] = root;
      v = next;
    }
    return root;
  };
  std::vector<int> roots;
  for (const int v : order) {
    const size_t sv = static_cast<size_t>(v);
    const float level = surface.distance[sv];
    roots.clear();
    for (int e = surface.offsets[sv]; e < surface.offsets[sv + 1]; ++e) {
      const int n = surface.neighbours[static_cast<size_t>(e)];
      if (parent[static_cast<size_t>(n)] >= 0) roots.push_back(find(n));
    }
    std::sort(roots.begin(), roots.end());
    roots.erase(std::unique(roots.begin(), roots.end()), roots.end());
    if (roots.empty()) {
      parent[sv] = v;
      tip[sv] = level;
      single[sv] = 1;
      pieces.label[sv] = v;
      continue;
    }
    std::sort(roots.begin(), roots.end(), [&tip](int a, int b) {
      return tip[static_cast<size_t>(a)] > tip[static_cast<size_t>(b)] ||
             (tip[static_cast<size_t>(a)] == tip[static_cast<size_t>(b)] && a < b);
    });
    const int elder = roots.front();
    const size_t se = static_cast<size_t>(elder);
    for (size_t k = 1; k < roots.size(); ++k) {
      const size_t r = static_cast<size_t>(roots[k]);
      if (tip[r] - level < apart) {
        alias[r] = single[se] ? elder : kPalm;
      } else {
        for (const size_t piece : {r, se}) {
          if (!single[piece]) continue;
          single[piece] = 0;
          pieces.web[piece] = level;
          pieces.fingers.push_back(static_cast<int>(piece));
        }
      }
      parent[r] = elder;
    }
    parent[sv] = elder;
    pieces.label[sv] = single[se] ? elder : kPalm;
  }
  for (int& label : pieces.label) {
    while (label >= 0 && alias[static_cast<size_t>(label)] != kUnlabelled)
      label = alias[static_cast<size_t>(label)];
  }
  return pieces;
}

// One finger's shape: the line through its cross-sections' centres (a point and the unit direction towards
// the tip), where its web and the end inside its tip lie along that line (metres from the point), and the
// distance at which it joins the rest.
struct FingerLine {
  Vec3 origin = Vec3::Zero();
  Vec3 direction = Vec3::UnitY();
  float webAlong = 0.0f;
  float endAlong = 0.0f;
  float web = 0.0f;
  Vec3 at(float along) const { return origin + along * direction; }
};

FingerLine fingerLine(std::span<const Vec3> positions, const HandSurface& surface,
                      const std::vector<int>& vertices, float web) {
  float top = web;
  for (const int v : vertices) top = std::max(top, surface.distance[static_cast<size_t>(v)]);
  const float span = std::max(top - web, 1e-6f);
  std::array<Vec3, kBins> sum;
  sum.fill(Vec3::Zero());
  std::array<int, kBins> count{};
  const auto binOf = [&](int v) {
    return std::clamp(static_cast<int>((surface.distance[static_cast<size_t>(v)] - web) / span * kBins), 0,
                      kBins - 1);
  };
  for (const int v : vertices) {
    const size_t b = static_cast<size_t>(binOf(v));
    sum[b] += positions[surface.vertices[static_cast<size_t>(v)]];
    ++count[b];
  }
  std::vector<Vec3> centres;
  for (size_t b = 1; b + 1 < kBins; ++b)
    if (count[b] > 0) centres.push_back(sum[b] / static_cast<float>(count[b]));
  FingerLine line;
  line.web = web;
  const Vec3 base = count[0] > 0 ? Vec3(sum[0] / static_cast<float>(count[0])) : centres.front();
  const Vec3 last =
      count[kBins - 1] > 0 ? Vec3(sum[kBins - 1] / static_cast<float>(count[kBins - 1])) : centres.back();
  Vec3 mean = Vec3::Zero();
  for (const Vec3& c : centres) mean += c;
  mean /= static_cast<float>(centres.size());
  Vec3 direction = last - base;
  if (centres.size() >= 2) {
    Mat3 spread = Mat3::Zero();
    for (const Vec3& c : centres) spread += (c - mean) * (c - mean).transpose();
    Eigen::SelfAdjointEigenSolver<Mat3> solver(spread);
    direction = solver.eigenvectors().col(2);
    if (direction.dot(last - base) < 0.0f) direction = -direction;
  }
  line.origin = mean;
  line.direction = direction.normalized();
  float radius = 0.0f, tipAlong = -std::numeric_limits<float>::infinity();
  int counted = 0;
  for (const int v : vertices) {
    const Vec3 offset = positions[surface.vertices[static_cast<size_t>(v)]] - mean;
    const float along = offset.dot(line.direction);
    tipAlong = std::max(tipAlong, along);
    const int b = binOf(v);
    if (b == 0 || b == kBins - 1) continue;
    radius += (offset - along * line.direction).norm();
    ++counted;
  }
  radius = counted > 0 ? radius / static_cast<float>(counted) : 0.0f;
  line.webAlong = (base - mean).dot(line.direction);
  line.endAlong = std::max(tipAlong - radius, line.webAlong);
  return line;
}

std::array<Vec3, kJointsPerFinger> fingerChainOf(const FingerLine& line, float knuckleBehindWeb) {
  const float span = line.endAlong - line.webAlong;
  const float knuckle = line.webAlong - knuckleBehindWeb * span;
  const float length = line.endAlong - knuckle;
  return {line.at(knuckle), line.at(knuckle + kFingerJointShares[0] * length),
          line.at(knuckle + kFingerJointShares[1] * length), line.at(line.endAlong)};
}

std::array<Vec3, kJointsPerFinger> thumbChainOf(const FingerLine& line, float middleLength) {
  const float base = line.endAlong - kThumbToMiddle * middleLength;
  const float length = line.endAlong - base;
  return {line.at(base), line.at(base + kThumbJointShares[0] * length),
          line.at(base + kThumbJointShares[1] * length), line.at(line.endAlong)};
}

// Which of five fingers is the thumb: the one that points furthest from the others' mean direction (the
// four fingers lie side by side, spread or not; the thumb leaves the palm at an angle).
size_t thumbOf(const std::vector<FingerLine>& lines) {
  size_t best = 0;
  float bestCosine = std::numeric_limits<float>::infinity();
  for (size_t candidate = 0; candidate < lines.size(); ++candidate) {
    Vec3 others = Vec3::Zero();
    for (size_t f = 0; f < lines.size(); ++f)
      if (f != candidate) others += lines[f].direction;
    const float cosine = lines[candidate].direction.dot(others.normalized());
    if (cosine < bestCosine) {
      bestCosine = cosine;
      best = candidate;
    }
  }
  return best;
}

std::string centimetres(float metres) {
  std::ostringstream text;
  text.precision(2);
  text << std::fixed << 100.0f * metres;
  return text.str();
}

}  // namespace

HandFingersFit fitHandFingers(std::span<const Vec3> positions, std::span<const std::uint32_t> indices,
                              const Vec3& wrist, const Vec3& extremity, float height) {
  HandFingersFit fit;
  const float handLength = (extremity - wrist).norm();
  if (!(handLength > kShortestHand * height)) {
    fit.note =
        "no fingers looked for: the hand is " + centimetres(handLength) + " cm from wrist to extremity";
    return fit;
  }
  const Vec3 axis = (extremity - wrist) / handLength;
  const HandSurface surface = handSurface(positions, indices, wrist, axis, handLength);
  const FingerPieces pieces = fingerPieces(surface, kFingerApart * handLength);
  if (pieces.fingers.size() != static_cast<size_t>(kFingersPerHand)) {
    fit.note = pieces.fingers.empty()
                   ? "no separate fingers (a mitten, a fist or fingers the mesh fuses): no finger joints"
                   : std::to_string(pieces.fingers.size()) + " separate fingers, not five: no finger joints";
    return fit;
  }
  std::vector<FingerLine> lines;
  for (const int finger : pieces.fingers) {
    std::vector<int> vertices;
    for (size_t v = 0; v < pieces.label.size(); ++v) {
      const float d = surface.distance[v];
      if (pieces.label[v] == finger && d >= pieces.web[static_cast<size_t>(finger)])
        vertices.push_back(static_cast<int>(v));
    }
    lines.push_back(fingerLine(positions, surface, vertices, pieces.web[static_cast<size_t>(finger)]));
  }
  const size_t thumb = thumbOf(lines);
  // The others across the knuckles away from the thumb, ordered by where their webs lie.
  std::vector<const FingerLine*> others;
  Vec3 mean = Vec3::Zero();
  for (size_t f = 0; f < lines.size(); ++f) {
    if (f == thumb) continue;
    others.push_back(&lines[f]);
    mean += lines[f].at(lines[f].webAlong);
  }
  mean /= static_cast<float>(others.size());
  Mat3 spread = Mat3::Zero();
  for (const FingerLine* line : others) {
    const Vec3 offset = line->at(line->webAlong) - mean;
    spread += offset * offset.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Mat3> solver(spread);
  Vec3 across = solver.eigenvectors().col(2);
  const FingerLine& thumbLine = lines[thumb];
  if (across.dot(thumbLine.at(thumbLine.webAlong) - mean) < 0.0f) across = -across;
  std::sort(others.begin(), others.end(), [&](const FingerLine* a, const FingerLine* b) {
    return a->at(a->webAlong).dot(across) > b->at(b->webAlong).dot(across);
  });
  std::vector<std::array<Vec3, kJointsPerFinger>> chains;
  for (size_t f = 0; f < others.size(); ++f)
    chains.push_back(fingerChainOf(*others[f], kKnuckleBehindWeb[f]));
  constexpr size_t kMiddle = 1;
  fit.fingers.push_back(thumbChainOf(thumbLine, (chains[kMiddle][3] - chains[kMiddle][0]).norm()));
  fit.fingers.insert(fit.fingers.end(), chains.begin(), chains.end());
  const auto share = [](float value) { return std::to_string(std::lround(100.0f * value)) + " %"; };
  const std::string tip = "the finger's tip, less its radius, on the line through its cross-sections";
  std::ostringstream thumbLength;
  thumbLength << "the thumb's line, " << kThumbToMiddle << " × the middle finger's length back from its tip";
  fit.foundFrom.push_back(
      {thumbLength.str(),
       "the thumb's line, " + share(kThumbJointShares[0]) + " of the way from its base to its tip",
       "the thumb's line, " + share(kThumbJointShares[1]) + " of the way from its base to its tip", tip});
  for (size_t f = 0; f < chains.size(); ++f) {
    fit.foundFrom.push_back(
        {"the finger's line, behind its web by " + share(kKnuckleBehindWeb[f]) + " of the web-to-tip length",
         "the finger's line, " + share(kFingerJointShares[0]) + " of the way from its knuckle to its tip",
         "the finger's line, " + share(kFingerJointShares[1]) + " of the way from its knuckle to its tip",
         tip});
  }
  float shortest = std::numeric_limits<float>::infinity(), longest = 0.0f;
  for (const FingerLine& line : lines) {
    shortest = std::min(shortest, line.endAlong - line.webAlong);
    longest = std::max(longest, line.endAlong - line.webAlong);
  }
  fit.note = "five fingers apart from the web over " + centimetres(shortest) + "–" + centimetres(longest) +
             " cm; the thumb joins the palm " + centimetres(lines[thumb].web) +
             " cm from the wrist; joints on each finger's line at anatomical shares";
  return fit;
}

}  // namespace rigforge
