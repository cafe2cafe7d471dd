#include "overlays/layer.h"

#include <charconv>
#include <string>

namespace scorpius::overlays {

Result<LayerSet> parseLayers(std::string_view list) {
  if (list == "all") return LayerSet::all();
  LayerSet set = LayerSet::none();
  if (list == "none" || list.empty()) return set;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string_view name = list.substr(start, comma - start);
    bool found = false;
    for (std::size_t i = 0; i < kLayerCount; ++i) {
      if (kLayerNames[i] == name) set = set.with(kAllLayers[i]), found = true;
    }
    if (!found) {
      std::string valid;
      for (const auto n : kLayerNames) valid += (valid.empty() ? "" : ",") + std::string(n);
      return Error{"--overlays:" + std::to_string(start + 1) + ": unknown layer '" +
                   std::string(name) + "' (valid: all, none, " + valid + ")"};
    }
    start = comma + 1;
  }
  return set;
}

Result<FocusSpec> parseFocus(std::string_view text) {
  FocusSpec spec;
  std::string_view digits = text;
  if (!digits.empty() && (digits[0] == 'L' || digits[0] == 'l')) spec.side = Side::Left;
  if (!digits.empty() && (digits[0] == 'R' || digits[0] == 'r')) spec.side = Side::Right;
  if (spec.side != Side::Unknown) digits.remove_prefix(1);
  int unum = 0;
  const auto res = std::from_chars(digits.data(), digits.data() + digits.size(), unum);
  if (digits.empty() || res.ec != std::errc() || res.ptr != digits.data() + digits.size() ||
      unum < 1 || unum > 11) {
    return Error{
        "--focus:1: expected a uniform number 1..11, optionally after L or R (\"7\", "
        "\"R7\"), found '" +
        std::string(text) + "'"};
  }
  spec.unum = unum;
  return spec;
}

}  // namespace scorpius::overlays
