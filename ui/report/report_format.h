#pragma once

#include "core/analysis/confidence.h"
#include "core/campaign/campaign_result.h"

#include <QString>
#include <optional>
#include <span>

namespace starbench::ui {

// The ECSS-E-ST-60-20C names of the error terms StarBench measures.
inline constexpr const char *kEcssTemporalNoise = "temporal noise";      // TE
inline constexpr const char *kEcssPixelSpatialError = "pixel spatial error";  // HSFE
inline constexpr const char *kEcssFovSpatialError = "FOV spatial error";  // LSFE
inline constexpr const char *kEcssBias = "bias";                          // LSFE bias

// How a report writes its numbers, so a table always shows the same digits.
QString formatArcsec(double value_arcsec);  // 3 decimals: "0.528"
QString formatPx(double value_px);          // 4 decimals: "0.0141"
QString formatNumber(double value, int decimals);
// "[0.501, 0.559] at 95 %"; an exact figure (lower == upper) reads "exact".
QString formatInterval(const ConfidenceInterval &interval_arcsec);
QString formatDegreesOfFreedom(double dof);  // "inf" for an exact figure

// A figure's sigma level as a report prints it: "1σ", "3σ", "mixed", "mean" (English).
QString sigmaLevelLabel(SigmaLevel level);
// The same, in the user's language, for the windows' tables.
QString sigmaLevelText(SigmaLevel level);

// The check of a quantity ("te_single.x", ...), if the result has one.
const SpecificationCheck *findCheck(std::span<const SpecificationCheck> checks, const std::string &quantity);
// "PASS" / "FAIL" as a report prints them.
QString checkVerdict(const SpecificationCheck &check);

} // namespace starbench::ui
