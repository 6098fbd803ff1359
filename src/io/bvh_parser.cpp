#include "bvh_parser.hpp"

#include <algorithm>
#include <unordered_map>

#include "bvh_tokenizer.hpp"

namespace rigforge::bvh {

namespace {

bool parseChannel(std::string_view word, Channel* channel) {
  static constexpr std::array<std::string_view, 6> kNames = {"Xposition", "Yposition", "Zposition",
                                                             "Xrotation", "Yrotation", "Zrotation"};
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (word == kNames[i]) {
      *channel = static_cast<Channel>(i);
      return true;
    }
  }
  return false;
}

// Recursive-descent reader of the text (iterative over the joint nesting, so deep files cannot overflow the
// stack). Every failure is an Error naming the line.
class Parser {
 public:
  Parser(std::string_view text, const std::string& file) : tokens_(text), file_(file) {}

  Result<ParsedFile> parse() {
    if (Status s = parseHierarchy(); !s) return s.error();
    if (Status s = parseMotion(); !s) return s.error();
    return std::move(parsed_);
  }

 private:
  Error error(int line, const std::string& message, ErrorCode code = ErrorCode::kParse) const {
    return makeError(code, message, file_, std::to_string(line));
  }

  Status parseHierarchy() {
    const Token magic = tokens_.next();
    if (magic.text != "HIERARCHY") {
      return error(magic.line,
                   "expected HIERARCHY at the start of a BVH file, found " + describe(magic.text));
    }
    for (;;) {
      const Token token = tokens_.next();
      if (token.text == "ROOT") {
        if (Status s = parseRoot(token.line); !s) return s;
      } else if (token.text == "MOTION") {
        if (parsed_.joints.empty())
          return error(token.line, "expected ROOT, found MOTION", ErrorCode::kInvalidData);
        return {};
      } else {
        return error(token.line, std::string("expected ") +
                                     (parsed_.joints.empty() ? "ROOT" : "ROOT or MOTION") + ", found " +
                                     describe(token.text));
      }
    }
  }

  // Opens a ROOT/JOINT (named on the rest of the line) or End Site block and its `{`.
  Status openJoint(int parent, bool endSite, int line, std::vector<int>& open) {
    ParsedJoint joint;
    joint.parent = parent;
    joint.endSite = endSite;
    joint.line = line;
    if (!endSite) {
      const Token name = tokens_.restOfLine();
      if (name.text.empty())
        return error(line, "expected a joint name, found " + describe(tokens_.next().text));
      joint.name = std::string(name.text);
      const auto [it, inserted] = firstLineOfName_.emplace(joint.name, line);
      if (!inserted) {
        return error(line,
                     "expected unique joint names, found a second '" + joint.name + "' (first on line " +
                         std::to_string(it->second) + ")",
                     ErrorCode::kInvalidData);
      }
    }
    const Token brace = tokens_.next();
    if (brace.text != "{") return error(brace.line, "expected '{', found " + describe(brace.text));
    open.push_back(static_cast<int>(parsed_.joints.size()));
    parsed_.joints.push_back(std::move(joint));
    return {};
  }

  Status parseRoot(int line) {
    std::vector<int> open;
    if (Status s = openJoint(kNoParent, false, line, open); !s) return s;
    while (!open.empty()) {
      const int current = open.back();
      const Token token = tokens_.next();
      const bool inEndSite = parsed_.joints[current].endSite;
      if (token.text == "}") {
        open.pop_back();
      } else if (token.text == "OFFSET") {
        if (Status s = parseOffset(parsed_.joints[current]); !s) return s;
      } else if (token.text == "CHANNELS" && !inEndSite) {
        if (Status s = parseChannels(parsed_.joints[current], token.line); !s) return s;
      } else if (token.text == "JOINT" && !inEndSite) {
        if (Status s = openJoint(current, false, token.line, open); !s) return s;
      } else if (token.text == "End" && !inEndSite) {
        const Token site = tokens_.next();
        if (site.text != "Site")
          return error(site.line, "expected 'Site' after 'End', found " + describe(site.text));
        if (Status s = openJoint(current, true, token.line, open); !s) return s;
      } else {
        const ParsedJoint& joint = parsed_.joints[current];
        const std::string block = joint.endSite ? "End Site" : "'" + joint.name + "'";
        const std::string expected =
            joint.endSite ? "OFFSET or '}'" : "OFFSET, CHANNELS, JOINT, End Site or '}'";
        return error(token.line, "expected " + expected + " in " + block + " (opened on line " +
                                     std::to_string(joint.line) + "), found " + describe(token.text));
      }
    }
    return {};
  }

  Status parseOffset(ParsedJoint& joint) {
    for (int axis = 0; axis < 3; ++axis) {
      const Token token = tokens_.next();
      const char* problem = nullptr;
      if (!parseFloat(token.text, &joint.offset[axis], &problem)) {
        return error(token.line,
                     std::string("expected ") + problem + " in OFFSET, found " + describe(token.text));
      }
    }
    return {};
  }

  Status parseChannels(ParsedJoint& joint, int line) {
    if (joint.channelCount > 0) return error(line, "expected one CHANNELS line per joint, found a second");
    const Token countToken = tokens_.next();
    long long count = 0;
    if (countToken.line != line) {
      return error(line, "expected a channel count from 0 to 6 after CHANNELS, found the end of the line");
    }
    if (!parseCount(countToken.text, kMaxChannelsPerJoint, &count)) {
      return error(line,
                   "expected a channel count from 0 to 6 after CHANNELS, found " + describe(countToken.text));
    }
    int found = 0;
    std::string_view rest = tokens_.restOfLine().text;
    while (!rest.empty()) {
      const std::size_t end =
          std::min(rest.size(),
                   static_cast<std::size_t>(std::find_if(rest.begin(), rest.end(), isBlank) - rest.begin()));
      const std::string_view word = rest.substr(0, end);
      rest.remove_prefix(end);
      while (!rest.empty() && isBlank(rest.front())) rest.remove_prefix(1);
      Channel channel{};
      if (!parseChannel(word, &channel)) {
        return error(line, "expected a channel name (Xposition ... Zrotation), found " + describe(word));
      }
      if (found == kMaxChannelsPerJoint) {
        return error(line, "expected " + std::to_string(count) + " channel names, found more");
      }
      for (int i = 0; i < found; ++i) {
        if (joint.channels[i] == channel) {
          return error(line, "expected each channel once per joint, found " + std::string(word) + " twice",
                       ErrorCode::kInvalidData);
        }
      }
      joint.channels[found++] = channel;
    }
    if (found != count) {
      return error(line,
                   "expected " + std::to_string(count) + " channel names, found " + std::to_string(found));
    }
    joint.channelCount = found;
    joint.firstValue = parsed_.valuesPerFrame;
    parsed_.valuesPerFrame += found;
    return {};
  }

  // `Frames:` or `Frame Time:` may be written with or without a space before the colon, and the number
  // may follow the colon directly.
  Status expectLabel(std::string_view first, std::string_view second, Token* value) {
    Token token = tokens_.next();
    const std::string label =
        second.empty() ? std::string(first) : std::string(first) + " " + std::string(second);
    if (!second.empty()) {
      if (token.text != first)
        return error(token.line, "expected '" + label + ":', found " + describe(token.text));
      token = tokens_.next();
    }
    std::string_view word = token.text;
    const std::string_view name = second.empty() ? first : second;
    if (!word.starts_with(name))
      return error(token.line, "expected '" + label + ":', found " + describe(word));
    word.remove_prefix(name.size());
    if (word.empty()) {
      token = tokens_.next();
      word = token.text;
    }
    if (!word.starts_with(':'))
      return error(token.line, "expected '" + label + ":', found " + describe(word));
    word.remove_prefix(1);
    if (word.empty()) {
      token = tokens_.next();
      word = token.text;
    }
    *value = Token{word, token.line};
    return {};
  }

  Status parseMotion() {
    Token framesToken;
    if (Status s = expectLabel("Frames", "", &framesToken); !s) return s;
    long long frames = 0;
    if (!parseCount(framesToken.text, 100'000'000, &frames)) {
      return error(framesToken.line, "expected a frame count, found " + describe(framesToken.text));
    }
    Token timeToken;
    if (Status s = expectLabel("Frame", "Time", &timeToken); !s) return s;
    const char* problem = nullptr;
    if (!parseFloat(timeToken.text, &parsed_.frameTime, &problem)) {
      return error(timeToken.line, std::string("expected ") + problem + " as the frame time, found " +
                                       describe(timeToken.text));
    }
    if (!(parsed_.frameTime > 0.0f)) {
      return error(timeToken.line,
                   "expected a positive frame time in seconds, found " + std::string(timeToken.text),
                   ErrorCode::kInvalidData);
    }
    if (!tokens_.lineIsEmpty()) {
      return error(tokens_.line(), "expected the end of the line after the frame time, found " +
                                       describe(tokens_.next().text));
    }
    tokens_.skipLine();
    parsed_.frameCount = static_cast<int>(frames);
    return parseFrames();
  }

  // The frame lines: one line per frame, each with exactly valuesPerFrame numbers. Blank and comment lines
  // are skipped.
  Status parseFrames() {
    const std::string_view text = tokens_.text();
    const char* p = text.data() + tokens_.position();
    const char* const end = text.data() + text.size();
    const int perFrame = parsed_.valuesPerFrame;
    const std::size_t expected =
        static_cast<std::size_t>(parsed_.frameCount) * static_cast<std::size_t>(perFrame);
    parsed_.values.reserve(std::min(expected, text.size() / 2 + 1));
    int line = tokens_.line();
    int frame = 0;
    while (p < end) {
      int count = 0;
      bool content = false;
      while (p < end && *p != '\n') {
        if (isBlank(*p)) {
          ++p;
          continue;
        }
        if (*p == '#' || (*p == '/' && p + 1 < end && p[1] == '/')) {
          while (p < end && *p != '\n') ++p;
          break;
        }
        const char* start = p;
        while (p < end && !isBlank(*p) && *p != '\n' && *p != '#' &&
               !(*p == '/' && p + 1 < end && p[1] == '/')) {
          ++p;
        }
        content = true;
        float value = 0.0f;
        const char* problem = nullptr;
        if (!parseFloat(std::string_view(start, static_cast<std::size_t>(p - start)), &value, &problem)) {
          return error(line, std::string("expected ") + problem + " as channel value " +
                                 std::to_string(count + 1) + ", found " +
                                 describe(std::string_view(start, static_cast<std::size_t>(p - start))));
        }
        if (count < perFrame && frame < parsed_.frameCount) parsed_.values.push_back(value);
        ++count;
      }
      if (content) {
        if (count != perFrame) {
          return error(line, "expected " + std::to_string(perFrame) + " channel values, found " +
                                 std::to_string(count));
        }
        ++frame;
        if (frame == parsed_.frameCount + 1) parsed_.firstExtraLine = line;
      }
      if (p < end) {
        ++p;
        ++line;
      }
    }
    // Without channels a frame has nothing to write, so frame lines cannot be counted. Well-formed frame
    // lines beyond the declared count are ignored (some exporters write one more, and other readers stop at
    // the count).
    parsed_.extraFrames = std::max(0, frame - parsed_.frameCount);
    if (frame < parsed_.frameCount && perFrame > 0) {
      return error(line, "expected " + std::to_string(parsed_.frameCount) +
                             " frame lines as 'Frames:' says, found " + std::to_string(frame));
    }
    return {};
  }

  Tokenizer tokens_;
  const std::string& file_;
  ParsedFile parsed_;
  std::unordered_map<std::string, int> firstLineOfName_;  // joint name → line of its block
};

}  // namespace

Result<ParsedFile> parseBvhText(std::string_view text, const std::string& file) {
  return Parser(text, file).parse();
}

}  // namespace rigforge::bvh
