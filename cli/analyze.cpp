#include "cli/analyze.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "agent/players.h"
#include "physics/constants.h"
#include "rules/game_codec.h"

namespace ghostball::cli {
namespace {

using agent::shots::Step;
using agent::shots::StepType;
using physics::Vec2;

constexpr double R = physics::kBallRadius;
constexpr double W = physics::kTableWidth;
constexpr double L = physics::kTableLength;
constexpr double kScale = 400.0;  // px per m
constexpr double kBorder = 24.0;  // px of rail around the cushion lines

// Table coordinates to SVG pixels: the table upright, the head string (y = 0.75 L) at the top.
double px(double x) {
  return kBorder + x * kScale;
}
double py(double y) {
  return kBorder + (L - y) * kScale;
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

const char* ballColour(physics::BallId id) {
  static constexpr std::array<const char*, 8> kColours = {
      "#ffffff", "#f2c200", "#1f4fc8", "#d62020", "#6a2c91", "#f07800", "#138a36", "#7a1f1f"};
  if (id == physics::kEightBall) return "#111111";
  if (id < 8) return kColours[id];
  if (id < 16) return kColours[id - 8];
  return "#888888";
}

// Heat colour for a fraction t in [0, 1] of the best rating: pale to dark green.
std::string heat(double t) {
  const auto mix = [t](double a, double b) {
    return static_cast<int>(std::lround(a + (b - a) * t));
  };
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", mix(200, 0), mix(235, 70), mix(200, 20));
  return buf;
}

Vec2 mid(Vec2 a, Vec2 b) {
  return (a + b) * 0.5;
}

}  // namespace

rules::GameState loadGameState(const std::string& text_or_path) {
  std::string text = text_or_path;
  if (std::ifstream in(text_or_path); in) {
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  // Trailing newlines of a file are not part of the state.
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' ')) {
    text.pop_back();
  }
  auto parsed = rules::parseGameState(text);
  if (!parsed) throw std::runtime_error("bad game state: " + physics::describe(parsed.error()));
  return parsed.value();
}

std::uint32_t playerMask(const rules::GameState& state) {
  std::uint32_t mask = 0;
  for (physics::BallId id : agent::legalTargets(state)) mask |= agent::shots::ballBit(id);
  return mask;
}

std::string analyzeSvg(const rules::GameState& state, const agent::shots::ShotGenerator& gen,
                       int paths, const agent::position::PixelGrid& grid) {
  std::ostringstream os;
  const double width = 2.0 * kBorder + W * kScale;
  const double height = 2.0 * kBorder + L * kScale;
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
     << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << fmt(width) << "\" height=\""
     << fmt(height) << "\" viewBox=\"0 0 " << fmt(width) << " " << fmt(height) << "\">\n";
  os << "<rect x=\"0\" y=\"0\" width=\"" << fmt(width) << "\" height=\"" << fmt(height)
     << "\" fill=\"#5a3a1a\"/>\n";
  os << "<rect x=\"" << fmt(px(0)) << "\" y=\"" << fmt(py(L)) << "\" width=\"" << fmt(W * kScale)
     << "\" height=\"" << fmt(L * kScale) << "\" fill=\"#d8eed8\"/>\n";

  // The heat map: rows of equal colour merged into one rect each. Cells against a ball next to
  // a pocket see huge windows; the scale is the 98th percentile of the rated cells.
  std::vector<float> rated;
  for (const auto& c : grid.cells) {
    if (c.margin_deg > 0.0f) rated.push_back(c.margin_deg);
  }
  double best = 0.0;
  if (!rated.empty()) {
    const auto k = rated.begin() + static_cast<std::ptrdiff_t>(rated.size() * 98 / 100);
    std::nth_element(rated.begin(), k, rated.end());
    best = *k;
  }
  constexpr int kLevels = 16;
  os << "<g id=\"heat\" shape-rendering=\"crispEdges\">\n";
  for (int j = 0; j < grid.ny && best > 0.0; ++j) {
    int i = 0;
    while (i < grid.nx) {
      const float m = grid.at(i, j).margin_deg;
      const int level =
          m <= 0.0f ? -1 : std::min(kLevels, 1 + static_cast<int>(m / best * (kLevels - 1)));
      int k = i + 1;
      while (k < grid.nx) {
        const float n = grid.at(k, j).margin_deg;
        const int l2 =
            n <= 0.0f ? -1 : std::min(kLevels, 1 + static_cast<int>(n / best * (kLevels - 1)));
        if (l2 != level) break;
        ++k;
      }
      if (level > 0) {
        const Vec2 lo = grid.centre(i, j) - Vec2{0.5 * grid.cell, 0.5 * grid.cell};
        os << "<rect x=\"" << fmt(px(lo.x)) << "\" y=\"" << fmt(py(lo.y + grid.cell))
           << "\" width=\"" << fmt((k - i) * grid.cell * kScale) << "\" height=\""
           << fmt(grid.cell * kScale) << "\" fill=\"" << heat(level / double{kLevels}) << "\"/>\n";
      }
      i = k;
    }
  }
  os << "</g>\n";

  // Pockets (ellipses, so that every circle is a ball) and the cushion lines.
  for (const agent::shots::PocketMouth& m : agent::shots::pocketMouths()) {
    const Vec2 c = mid(m.first, m.second);
    os << "<ellipse cx=\"" << fmt(px(c.x)) << "\" cy=\"" << fmt(py(c.y)) << "\" rx=\""
       << fmt(2.0 * R * kScale) << "\" ry=\"" << fmt(2.0 * R * kScale)
       << "\" fill=\"#000000\" opacity=\"0.6\"/>\n";
  }
  os << "<rect x=\"" << fmt(px(R)) << "\" y=\"" << fmt(py(L - R)) << "\" width=\""
     << fmt((W - 2.0 * R) * kScale) << "\" height=\"" << fmt((L - 2.0 * R) * kScale)
     << "\" fill=\"none\" stroke=\"#2a6a2a\" stroke-dasharray=\"4 4\"/>\n";

  // The best shots' paths, one polyline segment per step.
  os << "<g id=\"paths\" fill=\"none\" stroke-width=\"2\">\n";
  const auto& shots = gen.shots();
  for (int s = 0; s < paths && s < static_cast<int>(shots.size()); ++s) {
    const agent::shots::Shot& shot = shots[static_cast<std::size_t>(s)];
    const double opacity = 1.0 - 0.6 * s / std::max(1, paths);
    os << "<g stroke=\"" << (s == 0 ? "#c00000" : "#303030") << "\" opacity=\"" << fmt(opacity)
       << "\"><title>" << agent::shots::shotTypeName(shot.type) << " " << int{shot.ball} << " "
       << physics::pocketName(shot.pocket) << " " << fmt(shot.margin_deg) << " deg</title>\n";
    for (std::int32_t i = shot.root; i >= 0;) {
      const Step& st = gen.step(i);
      if (st.type != StepType::kCueStrike) {
        const Vec2 to = mid(st.target_first, st.target_second);
        os << "<line x1=\"" << fmt(px(st.start.x)) << "\" y1=\"" << fmt(py(st.start.y))
           << "\" x2=\"" << fmt(px(to.x)) << "\" y2=\"" << fmt(py(to.y)) << "\"/>\n";
      }
      i = st.next;
    }
    os << "</g>\n";
  }
  os << "</g>\n";

  // The balls.
  os << "<g id=\"balls\">\n";
  for (const physics::Ball& b : state.table) {
    if (!physics::isInPlay(b.state)) continue;
    const bool stripe = b.id >= 9 && b.id <= 15;
    os << "<circle cx=\"" << fmt(px(b.pos.x)) << "\" cy=\"" << fmt(py(b.pos.y)) << "\" r=\""
       << fmt(R * kScale) << "\" fill=\"" << ballColour(b.id) << "\" stroke=\""
       << (stripe ? "#ffffff" : "#000000") << "\" stroke-width=\"" << (stripe ? "3" : "1")
       << "\"/>\n";
    if (b.id != physics::kCueBall) {
      os << "<text x=\"" << fmt(px(b.pos.x)) << "\" y=\"" << fmt(py(b.pos.y) + 4.0)
         << "\" font-size=\"11\" text-anchor=\"middle\" fill=\""
         << (b.id == 1 || b.id == 9 ? "#000000" : "#ffffff") << "\">" << int{b.id} << "</text>\n";
    }
  }
  os << "</g>\n</svg>\n";
  return os.str();
}

int runAnalyze(const AnalyzeOptions& options, std::ostream& out) {
  const rules::GameState state = loadGameState(options.state);
  const std::uint32_t mask = playerMask(state);
  agent::shots::ShotGenerator gen;
  agent::shots::ShotOptions so;
  so.pocketable = so.first_hit = mask;
  const auto& shots = gen.generate(state.table, so);
  out << shots.size() << " candidate shots for the player to move (balls";
  for (physics::BallId id = 1; id < 16; ++id) {
    if ((mask & agent::shots::ballBit(id)) != 0) out << " " << int{id};
  }
  out << ")\n";
  out << "   #  type         ball  pocket  first  margin (deg)  phi (deg)\n";
  const std::size_t n = options.list > 0
                            ? std::min(shots.size(), static_cast<std::size_t>(options.list))
                            : shots.size();
  for (std::size_t i = 0; i < n; ++i) {
    const agent::shots::Shot& s = shots[i];
    out << std::setw(4) << i + 1 << "  " << std::left << std::setw(12)
        << agent::shots::shotTypeName(s.type) << std::right << std::setw(5) << int{s.ball}
        << std::setw(8) << physics::pocketName(s.pocket) << std::setw(7) << int{s.first}
        << std::fixed << std::setprecision(3) << std::setw(14) << s.margin_deg
        << std::setprecision(2) << std::setw(11) << s.phi_deg << "\n";
  }
  if (n < shots.size()) out << "   ... " << shots.size() - n << " more\n";
  if (!options.svg.empty()) {
    agent::position::PixelOptions po;
    po.cell = options.cell;
    po.pocketable = mask;
    const agent::position::PixelGrid grid = agent::position::pixelRating(state.table, po);
    std::ofstream svg(options.svg);
    if (!svg) throw std::runtime_error("cannot write " + options.svg);
    svg << analyzeSvg(state, gen, options.paths, grid);
    if (!svg) throw std::runtime_error("cannot write " + options.svg);
    out << "wrote " << options.svg << " (heat map " << grid.nx << "x" << grid.ny
        << ", best cell margin " << std::setprecision(3) << grid.maxMargin() << " deg)\n";
  }
  return 0;
}

}  // namespace ghostball::cli
