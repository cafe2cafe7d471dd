#include "protocol/roboviz_scene.h"

#include <iterator>
#include <type_traits>

namespace scorpius::protocol {

void RoboVizSets::apply(const RoboVizCommand& command) {
  std::visit(
      [this](const auto& c) {
        using T = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<T, RvShape>) {
          if (shapes_ >= maxShapes_) {
            ++droppedShapes_;
            return;
          }
          sets_[c.set].back.push_back(c);
          ++shapes_;
        } else if constexpr (std::is_same_v<T, RvSwap>) {
          swap(c.prefix);
        } else if constexpr (std::is_same_v<T, RvAgentAnnotation>) {
          agentAnnotations_[agentKey(c.agent)] = c;
        } else if constexpr (std::is_same_v<T, RvAgentAnnotationClear>) {
          agentAnnotations_.erase(agentKey(c.agent));
        } else {
          selected_ = c.agent;
        }
      },
      command);
}

void RoboVizSets::swap(const std::string& prefix) {
  ++swaps_;
  // Sets are ordered by name, so those starting with `prefix` form one contiguous range.
  for (auto it = sets_.lower_bound(prefix); it != sets_.end();) {
    if (it->first.compare(0, prefix.size(), prefix) != 0) break;
    shapes_ -= it->second.front.size();
    it->second.front = std::move(it->second.back);
    it->second.back.clear();
    // An empty set draws nothing: forgetting it keeps one-off set names from piling up.
    it = it->second.front.empty() ? sets_.erase(it) : std::next(it);
  }
}

RvVisible RoboVizSets::visible() const {
  RvVisible out;
  for (const auto& [name, set] : sets_) {
    out.shapes.insert(out.shapes.end(), set.front.begin(), set.front.end());
  }
  for (const auto& [key, annotation] : agentAnnotations_)
    out.agentAnnotations.push_back(annotation);
  out.selected = selected_;
  return out;
}

}  // namespace scorpius::protocol
