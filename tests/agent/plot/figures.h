#pragma once
// The figures that are more than a set of membership curves: the pass surface (Fig. 6), the
// strategy against the ball per ownership, the positioning distances (Fig. 9) and the
// formations' strategic areas under three strategies.

#include <string>

#include "agent/fuzzy/pass_type_engine.h"
#include "agent/fuzzy/positioning_engine.h"
#include "agent/fuzzy/strategy_engine.h"
#include "chart.h"
#include "soccer/result.h"

namespace scorpius::agent::plot {

struct FigureContext {
  std::string outDir;
  std::string fontPath;
};

Status passSurfaceFigure(const FigureContext& ctx, PassTypeEngine& pass, const std::string& file);
Status strategyCurveFigure(const FigureContext& ctx, StrategyEngine& strategy,
                           const std::string& file);
Status positioningFigure(const FigureContext& ctx, PositioningEngine& positioning,
                         const std::string& file);
Status formationFigure(const FigureContext& ctx, const std::string& formationPath,
                       StrategyEngine& strategy, const std::string& file);

}  // namespace scorpius::agent::plot
