#include "retrieval/segment_prior.h"

#include <algorithm>
#include <cmath>

namespace ms {

double durationPriorCost(double seconds, double weight, double priorSeconds) {
  if (weight == 0 || priorSeconds <= 0) return 0;
  return weight * std::max(0.0, std::log(priorSeconds / std::max(seconds, 1e-6)));
}

double lineSpeedCost(double drawnPx, double pathPx, double floorPx, double weight) {
  if (weight == 0) return 0;
  const double f = std::max(floorPx, 1e-6);
  return weight * std::max(0.0, std::log((std::max(drawnPx, 0.0) + f) / (std::max(pathPx, 0.0) + f)));
}

double travelOverrunCost(double referencePx, double pathPx, double floorPx, double margin, double weight) {
  if (weight == 0) return 0;
  const double f = std::max(floorPx, 1e-6);
  const double r = (std::max(pathPx, 0.0) + f) / (std::max(referencePx, 0.0) + f);
  return weight * std::max(0.0, std::log(r) - std::log(std::max(margin, 1.0)));
}

double targetDurationCost(double seconds, double targetSeconds, double tolerance, double weight) {
  if (weight == 0 || !(targetSeconds > 0)) return 0;
  const double r = std::abs(std::log(std::max(seconds, 1e-6) / targetSeconds));
  return weight * std::max(0.0, r - std::log(std::max(tolerance, 1.0)));
}

}  // namespace ms
