#include "physics/table.h"

#include <array>

namespace ghostball::physics {
namespace {

constexpr std::array<std::string_view, 7> kPocketNames = {
    "SW", "W", "NW", "NE", "E", "SE", "UNKNOWN_POCKET"};

}  // namespace

std::string_view pocketName(Pocket p) {
  const auto i = static_cast<std::size_t>(p);
  return i < kPocketNames.size() ? kPocketNames[i] : "UNKNOWN_POCKET";
}

bool pocketFromName(std::string_view name, Pocket& out) {
  for (std::size_t i = 0; i < kPocketNames.size(); ++i) {
    if (kPocketNames[i] == name) {
      out = static_cast<Pocket>(i);
      return true;
    }
  }
  return false;
}

std::string_view railName(Rail r) {
  switch (r) {
    case Rail::kSW:
      return "SW_RAIL";
    case Rail::kNW:
      return "NW_RAIL";
    case Rail::kN:
      return "N_RAIL";
    case Rail::kNE:
      return "NE_RAIL";
    case Rail::kSE:
      return "SE_RAIL";
    case Rail::kS:
      return "S_RAIL";
    case Rail::kUnknown:
      break;
  }
  return "UNKNOWN_BOUNDARY";
}

bool railFromName(std::string_view name, Rail& out) {
  for (Rail r : {Rail::kSW, Rail::kNW, Rail::kN, Rail::kNE, Rail::kSE, Rail::kS}) {
    if (railName(r) == name) {
      out = r;
      return true;
    }
  }
  return false;
}

Vec2 pocketAimPoint(Pocket p) {
  constexpr double d = kCornerPocketInset;
  constexpr double W = kTableWidth;
  constexpr double L = kTableLength;
  switch (p) {
    case Pocket::kSW:
      return {d / 2, d / 2};
    case Pocket::kW:
      return {0.0, L / 2};
    case Pocket::kNW:
      return {d / 2, L - d / 2};
    case Pocket::kNE:
      return {W - d / 2, L - d / 2};
    case Pocket::kE:
      return {W, L / 2};
    case Pocket::kSE:
      return {W - d / 2, d / 2};
    case Pocket::kUnknown:
      break;
  }
  return {};
}

}  // namespace ghostball::physics
