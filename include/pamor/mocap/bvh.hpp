// BVH (Biovision hierarchy) motion capture: a strict reader and the skeleton's forward kinematics.
//
// HIERARCHY: ROOT / JOINT / End Site blocks with OFFSET and CHANNELS (any of the six channel names,
// in any order; rotations compose in the listed order, R = R(c1) * R(c2) * R(c3), angles in
// degrees). MOTION: "Frames: N", "Frame Time: dt", then N rows of exactly as many numbers as the
// hierarchy declares channels. Built for untrusted input: every defect is a pamor::Error
// "<source>:<line>: <what>", the nesting is walked without recursion, and a declared frame count is
// checked against the bytes left in the file before anything is allocated for it.
//
// Forward kinematics gives every joint's world position and orientation. A joint's local
// translation is its OFFSET, except that the components it has position channels for are taken
// from those channels (BVH files such as Bandai's repeat the offset in every joint's position
// channels; the root's are its world position).
//
// The project's frame is Z-up, x forward, metres (docs/design.md §1). BvhImport states the file's
// frame: `unit_scale` multiplies lengths (0.01 for centimetres) and `up` names the file's up axis.
// For a Y-up file the axes map as file +Z -> x (forward), file +X -> y (left), file +Y -> z (up),
// a proper rotation, so a Y-up performer facing +Z (Bandai) faces +x. A Z-up file is taken as is
// (its +x forward). Orientations are converted the same way: the columns of a converted joint
// rotation are the joint's own local axes expressed in the Z-up world.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "pamor/io/numeric_csv.hpp"
#include "pamor/math/rotation.hpp"
#include "pamor/util/error.hpp"

namespace pamor::mocap {

enum class BvhChannel { kXposition, kYposition, kZposition, kXrotation, kYrotation, kZrotation };

struct BvhJoint {
  std::string name;            ///< "End Site" children are stored as `end_site` of their joint, not here
  int parent = -1;             ///< index into BvhClip::joints; -1 for the root
  Vec3<double> offset = Vec3<double>::Zero();  ///< file units, parent frame
  std::vector<BvhChannel> channels;
  std::size_t first_channel = 0;  ///< column of channels[0] in a motion row
  bool has_end_site = false;
  Vec3<double> end_site = Vec3<double>::Zero();  ///< End Site offset, file units
};

/// A parsed file, in the file's own units and axes.
struct BvhClip {
  std::vector<BvhJoint> joints;  ///< depth-first, parents before children
  std::size_t num_channels = 0;
  std::size_t num_frames = 0;
  double frame_time = 0.0;       ///< seconds
  std::vector<double> motion;    ///< num_frames x num_channels, row-major

  double fps() const { return 1.0 / frame_time; }
  const double* frame(std::size_t t) const { return motion.data() + t * num_channels; }
  /// Index of the joint called `name`, or -1.
  int find(std::string_view name) const {
    for (std::size_t i = 0; i < joints.size(); ++i)
      if (joints[i].name == name) return int(i);
    return -1;
  }
};

enum class UpAxis { kY, kZ };

/// How the file's frame maps to the project's Z-up metres. Defaults: Bandai (centimetres, Y-up).
struct BvhImport {
  double unit_scale = 0.01;
  UpAxis up = UpAxis::kY;

  /// The axis change as a rotation matrix: file coordinates -> project coordinates.
  Mat3<double> axes() const {
    Mat3<double> c = Mat3<double>::Identity();
    if (up == UpAxis::kY) c << 0, 0, 1,  1, 0, 0,  0, 1, 0;  // x' = z, y' = x, z' = y
    return c;
  }
};

/// World position and orientation of every joint in one frame.
struct BvhPose {
  std::vector<Vec3<double>> position;
  std::vector<Mat3<double>> rotation;
};

namespace detail {

// Limits that keep hostile files from exhausting memory or time.
inline constexpr std::size_t kMaxBvhJoints = 4096;
inline constexpr std::size_t kMaxBvhDepth = 256;

class BvhLexer {
 public:
  BvhLexer(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  [[noreturn]] void fail(std::size_t line, const std::string& what) const {
    throw Error(source_ + ":" + std::to_string(line) + ": " + what);
  }
  [[noreturn]] void fail(const std::string& what) const { fail(line_, what); }

  /// The next whitespace-separated token; empty at the end of the text.
  std::string_view next() {
    skip_space();
    token_line_ = line_;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return text_.substr(start, pos_ - start);
  }
  std::string_view expect_token(const char* what) {
    const std::string_view t = next();
    if (t.empty()) fail("unexpected end of file, expected " + std::string(what));
    return t;
  }
  void expect(std::string_view word) {
    const std::string_view t = next();
    if (t != word)
      fail(token_line_, "expected '" + std::string(word) + "', found " + (t.empty() ? "end of file" : "'" + shorten(t) + "'"));
  }
  double number(const char* what) {
    const std::string_view t = expect_token(what);
    double v = 0;
    if (!pamor::detail::parse_number(t, v)) fail(token_line_, std::string(what) + ": '" + shorten(t) + "' is not a finite number");
    return v;
  }
  std::size_t count(const char* what, std::size_t max) {
    const std::string_view t = expect_token(what);
    std::size_t v = 0;
    if (t.size() > 18) fail(token_line_, std::string(what) + ": '" + shorten(t) + "' is too large");
    for (char c : t) {
      if (c < '0' || c > '9') fail(token_line_, std::string(what) + ": '" + shorten(t) + "' is not a whole number");
      v = v * 10 + std::size_t(c - '0');
    }
    if (v > max) fail(token_line_, std::string(what) + " " + std::to_string(v) + " exceeds the limit " + std::to_string(max));
    return v;
  }

  /// Rest of the current line (for motion rows), advancing past its newline.
  std::string_view rest_of_line() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    const std::string_view l = text_.substr(start, pos_ - start);
    if (pos_ < text_.size()) {
      ++pos_;
      ++line_;
    }
    return l;
  }
  bool at_end() const { return pos_ >= text_.size(); }
  std::size_t line() const { return line_; }
  std::size_t token_line() const { return token_line_; }
  std::size_t bytes_left() const { return text_.size() - pos_; }

  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }
  static std::string shorten(std::string_view t) {
    std::string s(t.substr(0, 32));
    for (char& c : s)
      if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
    return t.size() > 32 ? s + "..." : s;
  }

 private:
  void skip_space() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }
  std::string_view text_;
  const std::string& source_;
  std::size_t pos_ = 0, line_ = 1, token_line_ = 1;
};

inline bool channel_from_name(std::string_view n, BvhChannel& c) {
  static constexpr std::array<std::pair<const char*, BvhChannel>, 6> kNames{{
      {"Xposition", BvhChannel::kXposition}, {"Yposition", BvhChannel::kYposition}, {"Zposition", BvhChannel::kZposition},
      {"Xrotation", BvhChannel::kXrotation}, {"Yrotation", BvhChannel::kYrotation}, {"Zrotation", BvhChannel::kZrotation}}};
  for (const auto& [name, ch] : kNames)
    if (n == name) {
      c = ch;
      return true;
    }
  return false;
}

// One statement per coordinate: the order in which function arguments are evaluated is unspecified.
inline Vec3<double> read_offset(BvhLexer& lex) {
  Vec3<double> v;
  v.x() = lex.number("OFFSET x");
  v.y() = lex.number("OFFSET y");
  v.z() = lex.number("OFFSET z");
  return v;
}

}  // namespace detail

/// Parses BVH text; `source` names it in errors (usually the path).
inline BvhClip parse_bvh(std::string_view text, const std::string& source) {
  detail::BvhLexer lex(text, source);
  BvhClip clip;
  if (text.find_first_not_of(" \t\r\n\f\v") == std::string_view::npos) throw Error(source + ": empty file");
  lex.expect("HIERARCHY");
  lex.expect("ROOT");

  // Walk the nesting with an explicit stack of open joints (-2 marks an open End Site).
  std::vector<int> open;
  auto begin_joint = [&](int parent) {
    const std::string_view name = lex.expect_token("a joint name");
    if (name == "{" || name == "}") lex.fail(lex.token_line(), "missing joint name");
    if (clip.joints.size() >= detail::kMaxBvhJoints) lex.fail("more than " + std::to_string(detail::kMaxBvhJoints) + " joints");
    if (clip.find(name) >= 0) lex.fail(lex.token_line(), "duplicate joint name '" + detail::BvhLexer::shorten(name) + "'");
    BvhJoint j;
    j.name = std::string(name);
    j.parent = parent;
    lex.expect("{");
    lex.expect("OFFSET");
    j.offset = detail::read_offset(lex);
    lex.expect("CHANNELS");
    const std::size_t n = lex.count("channel count", 6);
    const std::size_t count_line = lex.token_line();
    for (std::size_t c = 0; c < n; ++c) {
      const std::string_view cn = lex.next();
      BvhChannel ch{};
      if (cn.empty()) lex.fail("unexpected end of file in the CHANNELS of '" + j.name + "'");
      if (!detail::channel_from_name(cn, ch)) {
        if (lex.token_line() != count_line || cn == "JOINT" || cn == "End" || cn == "}" || cn == "{")
          lex.fail(lex.token_line(), "joint '" + j.name + "' declares " + std::to_string(n) + " channels but names " + std::to_string(c));
        lex.fail(lex.token_line(), "unknown channel '" + detail::BvhLexer::shorten(cn) + "' (expected X/Y/Z position or rotation)");
      }
      if (std::find(j.channels.begin(), j.channels.end(), ch) != j.channels.end())
        lex.fail(lex.token_line(), "channel '" + std::string(cn) + "' repeated in joint '" + j.name + "'");
      j.channels.push_back(ch);
    }
    j.first_channel = clip.num_channels;
    clip.num_channels += n;
    clip.joints.push_back(std::move(j));
    open.push_back(int(clip.joints.size() - 1));
    if (open.size() > detail::kMaxBvhDepth) lex.fail("nesting deeper than " + std::to_string(detail::kMaxBvhDepth));
  };

  begin_joint(-1);
  while (!open.empty()) {
    const std::string_view t = lex.next();
    if (t.empty()) lex.fail("unexpected end of file: " + std::to_string(open.size()) + " unclosed '{'");
    if (t == "}") {
      open.pop_back();
    } else if (t == "JOINT") {
      if (open.back() < 0) lex.fail(lex.token_line(), "JOINT inside an End Site");
      begin_joint(open.back());
    } else if (t == "End") {
      if (open.back() < 0) lex.fail(lex.token_line(), "End Site inside an End Site");
      lex.expect("Site");
      BvhJoint& parent = clip.joints[std::size_t(open.back())];
      if (parent.has_end_site) lex.fail(lex.token_line(), "second End Site in joint '" + parent.name + "'");
      lex.expect("{");
      lex.expect("OFFSET");
      parent.end_site = detail::read_offset(lex);
      parent.has_end_site = true;
      lex.expect("}");
    } else if (t == "ROOT") {
      lex.fail(lex.token_line(), "more than one ROOT (only one skeleton per file is supported)");
    } else if (t == "MOTION") {
      lex.fail(lex.token_line(), "MOTION before the hierarchy is closed: " + std::to_string(open.size()) + " missing '}'");
    } else {
      lex.fail(lex.token_line(), "unexpected '" + detail::BvhLexer::shorten(t) + "' in the hierarchy (expected JOINT, End Site or '}')");
    }
  }

  lex.expect("MOTION");
  if (clip.num_channels == 0) lex.fail(lex.token_line(), "the hierarchy declares no channels");
  lex.expect("Frames:");
  const std::size_t frames_line = lex.token_line();
  // Each value needs at least one digit and one separator: refuse counts the file cannot hold.
  const std::size_t frames = lex.count("frame count", std::size_t(1) << 40);
  lex.expect("Frame");
  lex.expect("Time:");
  clip.frame_time = lex.number("frame time");
  if (!(clip.frame_time > 0.0)) lex.fail(lex.token_line(), "frame time must be positive");
  if (frames == 0) lex.fail(frames_line, "the file declares 0 frames");
  if (frames > lex.bytes_left() / (2 * clip.num_channels))
    lex.fail(frames_line, "declares " + std::to_string(frames) + " frames of " + std::to_string(clip.num_channels) +
                              " channels, more than the " + std::to_string(lex.bytes_left()) + " bytes left can hold");
  {
    const std::string_view tail = lex.rest_of_line();
    if (tail.find_first_not_of(" \t\r") != std::string_view::npos)
      lex.fail(lex.line() - 1, "unexpected text after the frame time");
  }
  clip.num_frames = frames;
  clip.motion.resize(frames * clip.num_channels);
  std::size_t row = 0;
  while (!lex.at_end()) {
    const std::size_t line_no = lex.line();
    const std::string_view l = lex.rest_of_line();
    std::size_t p = 0, col = 0;
    auto skip = [&] { while (p < l.size() && detail::BvhLexer::is_space(l[p])) ++p; };
    skip();
    if (p == l.size()) continue;  // blank line
    if (row == frames) lex.fail(line_no, "more frame rows than the declared " + std::to_string(frames));
    double* out = clip.motion.data() + row * clip.num_channels;
    while (p < l.size()) {
      std::size_t e = p;
      while (e < l.size() && !detail::BvhLexer::is_space(l[e])) ++e;
      const std::string_view tok = l.substr(p, e - p);
      if (col == clip.num_channels)
        lex.fail(line_no, "frame " + std::to_string(row + 1) + " has more than " + std::to_string(clip.num_channels) + " values");
      if (!pamor::detail::parse_number(tok, out[col]))
        lex.fail(line_no, "frame " + std::to_string(row + 1) + ", value " + std::to_string(col + 1) + ": '" +
                              detail::BvhLexer::shorten(tok) + "' is not a finite number");
      ++col;
      p = e;
      skip();
    }
    if (col != clip.num_channels)
      lex.fail(line_no, "frame " + std::to_string(row + 1) + " has " + std::to_string(col) + " values, expected " +
                            std::to_string(clip.num_channels));
    ++row;
  }
  if (row != frames)
    throw Error(source + ": the file declares " + std::to_string(frames) + " frames but holds " + std::to_string(row));
  return clip;
}

/// Reads and parses a BVH file.
inline BvhClip read_bvh(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw Error(path + ": read error");
  return parse_bvh(ss.str(), path);
}

/// Rotation about a coordinate axis by `deg` degrees.
inline Mat3<double> bvh_axis_rotation(BvhChannel c, double deg) {
  const double a = deg * kPi<double> / 180.0;
  switch (c) {
    case BvhChannel::kXrotation: return rot_x(a);
    case BvhChannel::kYrotation: return rot_y(a);
    default: return rot_z(a);
  }
}

/// Forward kinematics of frame `t`, converted to the project's frame by `conv`. `out` is resized
/// once and reused, so a loop over frames does not allocate.
inline void bvh_pose(const BvhClip& clip, std::size_t t, const BvhImport& conv, BvhPose& out) {
  const std::size_t n = clip.joints.size();
  out.position.resize(n);
  out.rotation.resize(n);
  const double* v = clip.frame(t);
  const Mat3<double> C = conv.axes();
  for (std::size_t i = 0; i < n; ++i) {
    const BvhJoint& j = clip.joints[i];
    Vec3<double> local_p = j.offset;
    Mat3<double> local_R = Mat3<double>::Identity();
    for (std::size_t c = 0; c < j.channels.size(); ++c) {
      const double x = v[j.first_channel + c];
      switch (j.channels[c]) {
        case BvhChannel::kXposition: local_p.x() = x; break;
        case BvhChannel::kYposition: local_p.y() = x; break;
        case BvhChannel::kZposition: local_p.z() = x; break;
        default: local_R = local_R * bvh_axis_rotation(j.channels[c], x);
      }
    }
    if (j.parent < 0) {  // still in file axes; converted below
      out.position[i] = local_p;
      out.rotation[i] = local_R;
    } else {
      const std::size_t p = std::size_t(j.parent);
      out.position[i] = out.rotation[p] * local_p + out.position[p];
      out.rotation[i] = out.rotation[p] * local_R;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    out.position[i] = conv.unit_scale * (C * out.position[i]);
    out.rotation[i] = C * out.rotation[i];
  }
}

/// World position of joint `i`'s End Site in a pose from bvh_pose (project frame).
inline Vec3<double> bvh_end_site(const BvhClip& clip, const BvhPose& pose, std::size_t i, const BvhImport& conv) {
  return pose.position[i] + conv.unit_scale * (pose.rotation[i] * clip.joints[i].end_site);
}

}  // namespace pamor::mocap
