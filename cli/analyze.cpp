#include "cli/analyze.h"

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <ostream>
#include <stdexcept>
#include <vector>

#include "agent/players.h"
#include "cli/table_svg.h"
#include "physics/constants.h"
#include "physics/simulator.h"
#include "rules/game_codec.h"

namespace ghostball::cli {
namespace {

using agent::shots::Step;
using agent::shots::StepType;
using physics::Vec2;

constexpr double kPxPerM =
    400.0;  // px/m, above render's 300: the 10 px zone tags must stay legible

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
  TableSvg svg(kPxPerM);
  svg.heatMap(grid);
  if (layers.zones != nullptr) svg.shapeZones(*layers.zones, {layers.exclude, true});
  svg.centreLimits();
  svg.candidateShots(gen, paths);
  if (layers.cue_path != nullptr) svg.cuePath(layers.cue_path->points);
  if (layers.cue_path != nullptr && layers.crossings != nullptr) svg.crossings(*layers.crossings);
  svg.balls(state.table);
  return svg.str();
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
