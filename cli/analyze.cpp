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
#include "physics/simulator.h"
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

const char* cushionName(agent::shots::Cushion c) {
  switch (c) {
    case agent::shots::Cushion::kSouth:
      return "S";
    case agent::shots::Cushion::kNorth:
      return "N";
    case agent::shots::Cushion::kWest:
      return "W";
    case agent::shots::Cushion::kEast:
      return "E";
    case agent::shots::Cushion::kNone:
      break;
  }
  return "?";
}

std::string points(const agent::position::ConvexPolygon& p) {
  std::string s;
  for (int i = 0; i < p.count; ++i) {
    if (i > 0) s += ' ';
    s += fmt(px(p[i].x)) + "," + fmt(py(p[i].y));
  }
  return s;
}

// Shape zones (figure 2.7): tinted in their ball's colour, more opaque the better rated, with
// one "ball→pocket" tag at the best zone of each pair.
void drawShapeZones(std::ostream& os, const agent::position::ShapeZones& zones,
                    std::uint32_t exclude) {
  std::vector<agent::position::ShapeZone> list;
  for (const agent::position::ShapeZone& z : zones.zones()) {
    if ((exclude & agent::shots::ballBit(z.ball)) == 0) list.push_back(z);
  }
  os << "<g id=\"shape-zones\" stroke=\"#000000\" stroke-opacity=\"0.25\" "
        "stroke-width=\"0.5\">\n";
  for (const agent::position::ShapeZone& z : list) {
    os << "<polygon points=\"" << points(z.polygon) << "\" fill=\"" << ballColour(z.ball)
       << "\" fill-opacity=\"" << fmt(0.05 + 0.3 * z.rating) << "\"><title>ball " << int{z.ball}
       << " " << physics::pocketName(z.pocket) << " rating " << std::setprecision(2) << std::fixed
       << z.rating << " margin " << z.margin_deg << " deg</title></polygon>\n";
  }
  os << "</g>\n<g id=\"zone-tags\" font-size=\"10\" text-anchor=\"middle\">\n";
  std::vector<bool> tagged(list.size(), false);
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (tagged[i]) continue;
    std::size_t best = i;
    for (std::size_t k = i; k < list.size(); ++k) {
      if (list[k].ball != list[i].ball || list[k].pocket != list[i].pocket) continue;
      tagged[k] = true;
      if (list[k].rating > list[best].rating) best = k;
    }
    const Vec2 c = list[best].centre;
    os << "<text x=\"" << fmt(px(c.x)) << "\" y=\"" << fmt(py(c.y) + 3.0) << "\">"
       << int{list[best].ball} << "&#8594;" << physics::pocketName(list[best].pocket)
       << "</text>\n";
  }
  os << "</g>\n";
}

// The simulated cue path and its crossing zones (figures 2.9, 2.10): rhombi outlined, the
// merged zones filled by rating, a cross at each zone's aiming point on the path.
void drawCrossings(std::ostream& os, const agent::position::CuePath& path,
                   const agent::position::CrossingZones* crossings) {
  os << "<g id=\"cue-path\"><polyline fill=\"none\" stroke=\"#ffffff\" stroke-width=\"2\" "
        "stroke-dasharray=\"6 3\" points=\"";
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    if (i > 0) os << ' ';
    os << fmt(px(path.points[i].x)) << "," << fmt(py(path.points[i].y));
  }
  os << "\"/></g>\n";
  if (crossings == nullptr) return;
  os << "<g id=\"crossings\" fill=\"none\" stroke=\"#ff6a00\" stroke-width=\"1\">\n";
  for (const agent::position::Rhombus& r : crossings->allRhombi()) {
    os << "<polygon points=\"" << points(r.polygon) << "\" stroke-dasharray=\"2 2\"/>\n";
  }
  for (const agent::position::CrossingZone& z : crossings->zones()) {
    os << "<g fill=\"#ff6a00\" fill-opacity=\"" << fmt(0.2 + 0.5 * z.rating)
       << "\" stroke-width=\"1.5\"><title>crossing at " << std::setprecision(2) << std::fixed
       << z.s_centre << " m, rating " << z.rating << "</title>\n";
    for (int k = z.first; k < z.first + z.count; ++k) {
      os << "<polygon points=\"" << points(crossings->rhombi()[static_cast<std::size_t>(k)].polygon)
         << "\"/>\n";
    }
    const double x = px(z.centre.x);
    const double y = py(z.centre.y);
    os << "<path d=\"M" << fmt(x - 5) << "," << fmt(y - 5) << " L" << fmt(x + 5) << ","
       << fmt(y + 5) << " M" << fmt(x - 5) << "," << fmt(y + 5) << " L" << fmt(x + 5) << ","
       << fmt(y - 5) << "\" stroke=\"#000000\" stroke-width=\"2\"/>\n</g>\n";
  }
  os << "</g>\n";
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

std::uint32_t shotBalls(const agent::shots::ShotGenerator& gen, const agent::shots::Shot& shot) {
  std::uint32_t mask = 0;
  for (std::int32_t i = shot.root; i >= 0;) {
    const Step& st = gen.step(i);
    for (const physics::BallId b : {st.ball, st.other}) {
      if (b != physics::kCueBall && b < 16) mask |= agent::shots::ballBit(b);
    }
    i = st.next;
  }
  return mask;
}

std::string analyzeSvg(const rules::GameState& state, const agent::shots::ShotGenerator& gen,
                       int paths, const agent::position::PixelGrid& grid, const SvgLayers& layers) {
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
  if (layers.zones != nullptr) drawShapeZones(os, *layers.zones, layers.exclude);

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
  if (layers.cue_path != nullptr) drawCrossings(os, *layers.cue_path, layers.crossings);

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

  agent::position::ShapeZones zones;
  if (options.zones || options.shot > 0) {
    agent::position::ShapeZoneOptions zo;
    zo.pocketable = mask;
    zones.compute(state.table, zo);
    out << zones.zones().size() << " shape zones";
    if (const auto p = zones.placement()) {
      out << "; ball in hand: (" << std::fixed << std::setprecision(3) << p->point.x << ", "
          << p->point.y << ") for ball "
          << int{zones.zones()[static_cast<std::size_t>(p->zone)].ball} << ", rating " << p->rating;
    }
    out << "\n";
  }
  agent::position::CuePath path;
  agent::position::CrossingZones crossings;
  if (options.shot > 0) {
    if (static_cast<std::size_t>(options.shot) > shots.size()) {
      throw std::runtime_error("--shot " + std::to_string(options.shot) + ": there are only " +
                               std::to_string(shots.size()) + " candidates");
    }
    const agent::shots::Shot& shot = shots[static_cast<std::size_t>(options.shot - 1)];
    physics::TableState post = state.table;
    physics::Simulator sim;
    physics::EventLog log;
    const physics::ShotParams params{0.0, 0.0, 25.0, shot.phi_deg, options.speed};
    const physics::ShotOutcome result = sim.simulate(post, params, &log);
    out << "shot " << options.shot << " (" << agent::shots::shotTypeName(shot.type) << " "
        << int{shot.ball} << " " << physics::pocketName(shot.pocket) << ") simulated at "
        << std::setprecision(2) << options.speed << " m/s: ";
    if (!result.ok()) {
      out << physics::shotErrorName(result.error) << "\n";
    } else {
      out << (result.summary.wasPocketed(shot.ball) ? "pocketed" : "missed") << " ball "
          << int{shot.ball};
      agent::position::cuePathFromLog(log, path);
      if (path.pocketed) {
        out << ", cue ball pocketed";
      } else if (!path.points.empty()) {
        out << ", cue ball stops at (" << std::setprecision(3) << path.points.back().x << ", "
            << path.points.back().y << ")";
      }
      out << "\n";
      // The "both" step: the cue ball's own events after its strike, as the shot's branch.
      const std::int32_t branch = gen.addBranch(static_cast<std::size_t>(options.shot - 1), log);
      out << "cue ball after the strike:";
      if (branch < 0) out << " no further contact";
      for (std::int32_t i = branch; i >= 0; i = gen.step(i).next) {
        const Step& st = gen.step(i);
        if (st.type == StepType::kRail) out << " rail " << cushionName(st.cushion) << ",";
        if (st.type == StepType::kKiss) out << " kiss " << int{st.other} << ",";
        if (st.type == StepType::kPocket)
          out << " pocket " << physics::pocketName(st.pocket) << ",";
      }
      out << "\n";
      agent::position::CrossingOptions co;
      co.exclude = shotBalls(gen, shot);
      const std::vector<Vec2> tail = agent::position::afterFirstContact(path);
      crossings.compute(tail, zones.zones(), co);
      out << crossings.zones().size() << " crossing zones rated above " << co.min_rating << " (of "
          << crossings.allRhombi().size() << " crossings) on the cue path after its "
          << "first contact:\n";
      for (const agent::position::CrossingZone& z : crossings.zones()) {
        out << "  at " << std::setprecision(3) << z.s_centre << " m  (" << z.centre.x << ", "
            << z.centre.y << ")  rating " << z.rating << "  area " << std::setprecision(1)
            << z.area * 1e4 << " cm2  balls";
        for (physics::BallId id = 1; id < 16; ++id) {
          if ((z.balls & agent::shots::ballBit(id)) != 0) out << " " << int{id};
        }
        out << "  (" << z.count << " rhombi)\n";
      }
    }
  }

  if (!options.svg.empty()) {
    agent::position::PixelOptions po;
    po.cell = options.cell;
    po.pocketable = mask;
    const agent::position::PixelGrid grid = agent::position::pixelRating(state.table, po);
    std::ofstream svg(options.svg);
    if (!svg) throw std::runtime_error("cannot write " + options.svg);
    SvgLayers layers;
    if (options.zones) layers.zones = &zones;
    if (!path.points.empty()) {
      layers.cue_path = &path;
      layers.crossings = &crossings;
      layers.exclude = shotBalls(gen, shots[static_cast<std::size_t>(options.shot - 1)]);
    }
    svg << analyzeSvg(state, gen, options.paths, grid, layers);
    if (!svg) throw std::runtime_error("cannot write " + options.svg);
    out << "wrote " << options.svg << " (heat map " << grid.nx << "x" << grid.ny
        << ", best cell margin " << std::setprecision(3) << grid.maxMargin() << " deg)\n";
  }
  return 0;
}

}  // namespace ghostball::cli
