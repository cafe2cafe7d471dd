#include "overlays/layer.h"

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

}  // namespace scorpius::overlays
