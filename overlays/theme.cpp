#include "overlays/theme.h"

#include <cctype>
#include <charconv>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

namespace scorpius::overlays {

// Team colours are the renderer's matLeft/matRight; pass types run green -> amber -> red so
// the risk reads at a glance; everything else is chosen to stand out from grass green.
const std::array<ThemeEntry, kThemeColourCount> kThemeEntries = {{
    {"left_team", "", Layer::Areas, {0.0f, 0.75f, 1.0f, 1.0f}},
    {"right_team", "", Layer::Areas, {1.0f, 0.0f, 0.75f, 1.0f}},
    {"pass_secure", "secure pass", Layer::Passes, {0.2f, 1.0f, 0.3f, 0.9f}},
    {"pass_normal", "normal pass", Layer::Passes, {1.0f, 0.85f, 0.1f, 0.9f}},
    {"pass_risky", "risky pass", Layer::Passes, {1.0f, 0.3f, 0.15f, 0.9f}},
    {"pass_chosen", "chosen pass", Layer::Passes, {1.0f, 1.0f, 1.0f, 1.0f}},
    {"refused", "refused (dimmed)", Layer::Passes, {0.78f, 0.78f, 0.78f, 0.7f}},
    {"dribble_ok", "dribble cone", Layer::Dribble, {0.3f, 0.9f, 1.0f, 0.35f}},
    {"dribble_blocked", "opponent in cone", Layer::Dribble, {1.0f, 0.2f, 0.2f, 0.9f}},
    {"shoot_target", "shoot target (dt)", Layer::Shoot, {1.0f, 0.6f, 0.0f, 0.9f}},
    {"shoot_chosen", "chosen shot", Layer::Shoot, {1.0f, 1.0f, 0.3f, 1.0f}},
    {"ball_path", "ball path, 0.2 s ticks", Layer::BallPath, {1.0f, 1.0f, 0.0f, 1.0f}},
    {"ball_path_actual", "actual ball path", Layer::BallPath, {0.7f, 0.4f, 1.0f, 1.0f}},
    {"ball_stop", "predicted stop", Layer::BallPath, {1.0f, 0.5f, 0.0f, 1.0f}},
    {"marking", "marking", Layer::Marking, {1.0f, 0.45f, 0.8f, 0.95f}},
    {"nearest", "nearest to ball", Layer::Ownership, {1.0f, 1.0f, 1.0f, 0.95f}},
    {"owner_ours", "ball ours (1)", Layer::Ownership, {0.2f, 1.0f, 0.3f, 1.0f}},
    {"owner_theirs", "ball theirs (0)", Layer::Ownership, {1.0f, 0.3f, 0.15f, 1.0f}},
    {"owner_unknown", "ball undetermined (-1)", Layer::Ownership, {0.7f, 0.7f, 0.7f, 1.0f}},
    {"section", "", Layer::Strategy, {1.0f, 1.0f, 1.0f, 0.35f}},
    {"section_active", "ball section", Layer::Strategy, {1.0f, 1.0f, 1.0f, 0.12f}},
    {"say", "say message", Layer::Say, {1.0f, 0.95f, 0.6f, 1.0f}},
    {"panel", "", Layer::Legend, {0.0f, 0.0f, 0.0f, 0.62f}},
    {"text", "", Layer::Legend, {1.0f, 1.0f, 1.0f, 1.0f}},
}};

Theme defaultTheme() {
  Theme theme;
  for (std::size_t i = 0; i < kThemeColourCount; ++i) theme.colours[i] = kThemeEntries[i].colour;
  return theme;
}

namespace {

// A reader for exactly the theme's JSON shape; errors say line and column.
class ThemeReader {
 public:
  ThemeReader(std::string_view text, std::string_view input) : s_(text), input_(input) {}

  Result<Theme> read() {
    Theme theme = defaultTheme();
    expect('{');
    bool first = true;
    while (ok() && !peekIs('}')) {
      if (!first) expect(',');
      first = false;
      const std::string key = string();
      expect(':');
      if (key == "version") {
        const auto v = number();
        if (ok() && v != 1.0) fail("unsupported theme version");
      } else if (key == "colours") {
        colours(theme);
      } else if (ok()) {
        fail("unknown top-level key \"" + key + "\"");
      }
    }
    expect('}');
    skipSpace();
    if (ok() && pos_ != s_.size()) fail("text after the closing '}'");
    if (error_) return Error{*error_};
    return theme;
  }

 private:
  void colours(Theme& theme) {
    expect('{');
    bool first = true;
    while (ok() && !peekIs('}')) {
      if (!first) expect(',');
      first = false;
      const std::size_t keyPos = pos_;
      const std::string key = string();
      expect(':');
      std::optional<std::size_t> index;
      for (std::size_t i = 0; i < kThemeColourCount; ++i) {
        if (kThemeEntries[i].key == key) index = i;
      }
      if (ok() && !index) pos_ = keyPos, fail("unknown colour \"" + key + "\"");
      render::Rgba c;
      expect('[');
      c.r = channel(), expect(','), c.g = channel(), expect(','), c.b = channel();
      expect(','), c.a = channel(), expect(']');
      if (ok()) theme.colours[*index] = c;
    }
    expect('}');
  }
  float channel() {
    const double v = number();
    if (ok() && (v < 0.0 || v > 1.0)) fail("colour channel outside 0..1");
    return static_cast<float>(v);
  }
  double number() {
    skipSpace();
    double v = 0.0;
    const auto res = std::from_chars(s_.data() + pos_, s_.data() + s_.size(), v);
    if (res.ec != std::errc()) {
      fail("expected a number");
      return 0.0;
    }
    pos_ = static_cast<std::size_t>(res.ptr - s_.data());
    return v;
  }
  std::string string() {
    expect('"');
    std::string out;
    while (ok() && pos_ < s_.size() && s_[pos_] != '"') out += s_[pos_++];
    expect('"');
    return out;
  }
  void expect(char c) {
    skipSpace();
    if (!ok()) return;
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return;
    }
    fail(std::string("expected '") + c + "'");
  }
  bool peekIs(char c) {
    skipSpace();
    return pos_ < s_.size() && s_[pos_] == c;
  }
  void skipSpace() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  [[nodiscard]] bool ok() const { return !error_; }
  void fail(const std::string& what) {
    if (error_) return;
    int line = 1, column = 1;
    for (std::size_t i = 0; i < pos_ && i < s_.size(); ++i) {
      column = s_[i] == '\n' ? 1 : column + 1;
      line += s_[i] == '\n' ? 1 : 0;
    }
    const std::string found = pos_ < s_.size() ? "'" + std::string(1, s_[pos_]) + "'" : "end";
    error_ = std::string(input_) + ":" + std::to_string(line) + ":" + std::to_string(column) +
             ": " + what + ", found " + found;
  }

  std::string_view s_;
  std::string_view input_;
  std::size_t pos_ = 0;
  std::optional<std::string> error_;
};

}  // namespace

Result<Theme> parseTheme(std::string_view json, std::string_view inputName) {
  return ThemeReader(json, inputName).read();
}

Result<Theme> loadTheme(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path.string() + ": cannot open the theme file"};
  std::ostringstream text;
  text << in.rdbuf();
  return parseTheme(text.str(), path.string());
}

}  // namespace scorpius::overlays
