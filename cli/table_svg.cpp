#include "cli/table_svg.h"

#include <algorithm>
#include <cstdio>
#include <string_view>

#include "physics/constants.h"

namespace ghostball::cli {

namespace {

using physics::kBallRadius;
using physics::kTableLength;
using physics::kTableWidth;

constexpr double kRailPx = 30.0;     // drawn rail width around the cloth
constexpr double kCaptionPx = 18.0;  // per caption line

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Low ratings light, high ones dark red: the same reading as the analyze heat map.
std::string heatColour(double f) {
  f = std::clamp(f, 0.0, 1.0);
  const int r = 255;
  const int g = static_cast<int>(235.0 * (1.0 - f));
  const int b = static_cast<int>(160.0 * (1.0 - f));
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", r, g, b);
  return buf;
}

}  // namespace

const char* ballColour(physics::BallId id) {
  static constexpr const char* kColours[] = {"#f4f1e8", "#f2c200", "#1450c8", "#d2201e", "#5b2a86",
                                             "#f07d12", "#0c8a3c", "#7a1c1c", "#111111"};
  if (id <= 0 || id > 15) return kColours[0];
  return kColours[(id - 1) % 8 + 1];
}

TableSvg::TableSvg(double px_per_m)
    : scale_(px_per_m),
      width_(2.0 * kRailPx + kTableWidth * px_per_m),
      height_(2.0 * kRailPx + kTableLength * px_per_m) {}

double TableSvg::px(double x_m) const {
  return kRailPx + x_m * scale_;
}
double TableSvg::py(double y_m) const {
  return kRailPx + (kTableLength - y_m) * scale_;
}

void TableSvg::heatMap(const agent::position::PixelGrid& grid) {
  // The colour scale tops out at the 98th percentile of the rated cells: cells beside a ball
  // next to a pocket see huge windows and would wash out the rest.
  std::vector<float> rated;
  for (const auto& c : grid.cells)
    if (c.margin_deg > 0.0f) rated.push_back(c.margin_deg);
  if (rated.empty()) return;
  const auto nth = rated.begin() + static_cast<std::ptrdiff_t>(rated.size() * 98 / 100);
  std::nth_element(rated.begin(), nth, rated.end());
  const double top = *nth;
  // 16 colour levels; a row's run of cells on one level is one rect (keeps the file small).
  constexpr int kLevels = 16;
  const auto level = [&](int i, int j) {
    const float m = grid.at(i, j).margin_deg;
    return m <= 0.0f ? 0 : 1 + std::min(kLevels - 1, static_cast<int>(m / top * kLevels));
  };
  heat_ += "<g id=\"heat\" opacity=\"0.75\" shape-rendering=\"crispEdges\">\n";
  for (int j = 0; j < grid.ny; ++j) {
    for (int i = 0; i < grid.nx;) {
      const int l = level(i, j);
      int k = i + 1;
      while (k < grid.nx && level(k, j) == l) ++k;
      if (l > 0) {
        const physics::Vec2 c = grid.centre(i, j);
        heat_ += "<rect x=\"" + num(px(c.x - 0.5 * grid.cell)) + "\" y=\"" +
                 num(py(c.y + 0.5 * grid.cell)) + "\" width=\"" +
                 num((k - i) * grid.cell * scale_) + "\" height=\"" + num(grid.cell * scale_) +
                 "\" fill=\"" + heatColour(l / double{kLevels}) + "\"/>\n";
      }
      i = k;
    }
  }
  heat_ += "</g>\n";
}

std::string TableSvg::points(const agent::position::ConvexPolygon& polygon) const {
  std::string out;
  for (int i = 0; i < polygon.count; ++i) {
    if (i > 0) out += ' ';
    out += num(px(polygon[i].x)) + "," + num(py(polygon[i].y));
  }
  return out;
}

void TableSvg::shapeZones(const agent::position::ShapeZones& zones, const ZoneStyle& style) {
  std::vector<const agent::position::ShapeZone*> drawn;
  for (const agent::position::ShapeZone& z : zones.zones()) {
    if ((style.exclude & agent::shots::ballBit(z.ball)) == 0) drawn.push_back(&z);
  }
  zones_ +=
      "<g id=\"shape-zones\" stroke=\"#000000\" stroke-opacity=\"0.25\" stroke-width=\"0.5\">\n";
  for (const agent::position::ShapeZone* z : drawn) {
    const std::string pocket(physics::pocketName(z->pocket));
    zones_ += "<polygon class=\"zone\" data-ball=\"" + std::to_string(int{z->ball}) +
              "\" data-pocket=\"" + pocket + "\" data-rating=\"" + num(z->rating) + "\" points=\"" +
              points(z->polygon) + "\" fill=\"" + ballColour(z->ball) + "\" fill-opacity=\"" +
              num(0.05 + 0.3 * z->rating) + "\"";
    zones_ += style.labels ? "><title>ball " + std::to_string(int{z->ball}) + " " + pocket +
                                 " rating " + num(z->rating) + " margin " + num(z->margin_deg) +
                                 " deg</title></polygon>\n"
                           : std::string("/>\n");
  }
  zones_ += "</g>\n";
  if (!style.labels) return;
  zones_ +=
      "<g id=\"zone-tags\" font-family=\"sans-serif\" font-size=\"10\" "
      "text-anchor=\"middle\">\n";
  std::vector<bool> tagged(drawn.size(), false);
  for (std::size_t i = 0; i < drawn.size(); ++i) {
    if (tagged[i]) continue;
    const agent::position::ShapeZone* best = drawn[i];
    for (std::size_t k = i; k < drawn.size(); ++k) {
      if (drawn[k]->ball != drawn[i]->ball || drawn[k]->pocket != drawn[i]->pocket) continue;
      tagged[k] = true;
      if (drawn[k]->rating > best->rating) best = drawn[k];
    }
    zones_ += "<text x=\"" + num(px(best->centre.x)) + "\" y=\"" + num(py(best->centre.y) + 3.0) +
              "\">" + std::to_string(int{best->ball}) + "&#8594;" +
              std::string(physics::pocketName(best->pocket)) + "</text>\n";
  }
  zones_ += "</g>\n";
}

void TableSvg::centreLimits() {
  limits_ = "<rect id=\"centre-limits\" x=\"" + num(px(kBallRadius)) + "\" y=\"" +
            num(py(kTableLength - kBallRadius)) + "\" width=\"" +
            num((kTableWidth - 2.0 * kBallRadius) * scale_) + "\" height=\"" +
            num((kTableLength - 2.0 * kBallRadius) * scale_) +
            "\" fill=\"none\" stroke=\"#ffffff\" stroke-opacity=\"0.4\" "
            "stroke-dasharray=\"4 4\"/>\n";
}

void TableSvg::candidateShots(const agent::shots::ShotGenerator& gen, int count) {
  candidates_ += "<g id=\"paths\" fill=\"none\" stroke-width=\"2\">\n";
  const auto& shots = gen.shots();
  for (int s = 0; s < count && s < static_cast<int>(shots.size()); ++s) {
    const agent::shots::Shot& shot = shots[static_cast<std::size_t>(s)];
    candidates_ += "<g class=\"candidate\" stroke=\"" +
                   std::string(s == 0 ? "#c00000" : "#303030") + "\" opacity=\"" +
                   num(1.0 - 0.6 * s / std::max(1, count)) + "\"><title>" +
                   agent::shots::shotTypeName(shot.type) + " " + std::to_string(int{shot.ball}) +
                   " " + std::string(physics::pocketName(shot.pocket)) + " " +
                   num(shot.margin_deg) + " deg</title>\n";
    for (std::int32_t i = shot.root; i >= 0;) {
      const agent::shots::Step& st = gen.step(i);
      if (st.type != agent::shots::StepType::kCueStrike) {
        const physics::Vec2 to = (st.target_first + st.target_second) * 0.5;
        candidates_ += "<line x1=\"" + num(px(st.start.x)) + "\" y1=\"" + num(py(st.start.y)) +
                       "\" x2=\"" + num(px(to.x)) + "\" y2=\"" + num(py(to.y)) + "\"/>\n";
      }
      i = st.next;
    }
    candidates_ += "</g>\n";
  }
  candidates_ += "</g>\n";
}

void TableSvg::trajectory(physics::BallId ball, const std::vector<physics::Vec2>& points_m) {
  if (points_m.size() < 2) return;
  paths_ += "<polyline class=\"path\" data-id=\"" + std::to_string(ball) + "\" fill=\"none\"" +
            " stroke=\"" + (ball == physics::kCueBall ? "#ffffff" : ballColour(ball)) +
            "\" stroke-width=\"2\" stroke-opacity=\"0.8\" points=\"";
  for (const physics::Vec2& p : points_m) paths_ += num(px(p.x)) + "," + num(py(p.y)) + " ";
  paths_ += "\"/>\n";
}

void TableSvg::restingPlace(physics::BallId ball, physics::Vec2 pos_m) {
  rests_ += "<circle class=\"rest\" data-id=\"" + std::to_string(ball) + "\" cx=\"" +
            num(px(pos_m.x)) + "\" cy=\"" + num(py(pos_m.y)) + "\" r=\"" +
            num(kBallRadius * scale_) + "\" fill=\"none\" stroke=\"" + ballColour(ball) +
            "\" stroke-width=\"1.5\" stroke-dasharray=\"3 2\"/>\n";
}

void TableSvg::cuePath(const std::vector<physics::Vec2>& points_m) {
  cue_path_ +=
      "<g id=\"cue-path\"><polyline class=\"cue-path\" fill=\"none\" stroke=\"#ffffff\" "
      "stroke-width=\"2\" stroke-dasharray=\"6 3\" points=\"";
  for (std::size_t i = 0; i < points_m.size(); ++i) {
    if (i > 0) cue_path_ += ' ';
    cue_path_ += num(px(points_m[i].x)) + "," + num(py(points_m[i].y));
  }
  cue_path_ += "\"/></g>\n";
}

void TableSvg::crossings(const agent::position::CrossingZones& crossings) {
  crossings_ += "<g id=\"crossings\" fill=\"none\" stroke=\"#ff6a00\" stroke-width=\"1\">\n";
  for (const agent::position::Rhombus& r : crossings.allRhombi()) {
    crossings_ += "<polygon class=\"rhombus\" points=\"" + points(r.polygon) +
                  "\" stroke-dasharray=\"2 2\"/>\n";
  }
  for (const agent::position::CrossingZone& z : crossings.zones()) {
    crossings_ += "<g class=\"crossing\" fill=\"#ff6a00\" fill-opacity=\"" +
                  num(0.2 + 0.5 * z.rating) + "\" stroke-width=\"1.5\"><title>crossing at " +
                  num(z.s_centre) + " m, rating " + num(z.rating) + "</title>\n";
    for (int k = z.first; k < z.first + z.count; ++k) {
      crossings_ += "<polygon points=\"" +
                    points(crossings.rhombi()[static_cast<std::size_t>(k)].polygon) + "\"/>\n";
    }
    // The aiming point: a 10 px cross (a path, not a circle: only balls are circles).
    const double x = px(z.centre.x), y = py(z.centre.y);
    crossings_ += "<path class=\"aim\" d=\"M" + num(x - 5) + "," + num(y - 5) + " L" + num(x + 5) +
                  "," + num(y + 5) + " M" + num(x - 5) + "," + num(y + 5) + " L" + num(x + 5) +
                  "," + num(y - 5) + "\" stroke=\"#000000\" stroke-width=\"2\"/>\n</g>\n";
  }
  crossings_ += "</g>\n";
}

void TableSvg::balls(const physics::TableState& table, physics::BallId called,
                     physics::Pocket called_pocket) {
  called_pocket_ = called_pocket;
  const double r = kBallRadius * scale_;
  for (const physics::Ball& b : table) {
    if (!physics::isInPlay(b.state)) continue;
    const std::string x = num(px(b.pos.x)), y = num(py(b.pos.y));
    balls_ += "<g class=\"ball\" data-id=\"" + std::to_string(b.id) + "\"" +
              (b.id == lowest_ ? " data-lowest=\"1\">" : ">");
    if (b.id >= 9 && b.id <= 15) {
      // A stripe: white ball, a coloured band through the middle (clipped to the ball).
      const std::string clip = "clip" + std::to_string(b.id);
      balls_ += "<clipPath id=\"" + clip + "\"><circle cx=\"" + x + "\" cy=\"" + y + "\" r=\"" +
                num(r) + "\"/></clipPath><circle cx=\"" + x + "\" cy=\"" + y + "\" r=\"" + num(r) +
                "\" fill=\"#f4f1e8\"/><rect x=\"" + num(px(b.pos.x) - r) + "\" y=\"" +
                num(py(b.pos.y) - 0.55 * r) + "\" width=\"" + num(2 * r) + "\" height=\"" +
                num(1.1 * r) + "\" fill=\"" + ballColour(b.id) + "\" clip-path=\"url(#" + clip +
                ")\"/>";
    } else {
      balls_ += "<circle cx=\"" + x + "\" cy=\"" + y + "\" r=\"" + num(r) + "\" fill=\"" +
                ballColour(b.id) + "\"/>";
    }
    balls_ += "<circle cx=\"" + x + "\" cy=\"" + y + "\" r=\"" + num(r) +
              "\" fill=\"none\" stroke=\"#000\" stroke-width=\"0.6\"/>";
    if (b.id != physics::kCueBall) {
      balls_ += "<circle cx=\"" + x + "\" cy=\"" + y + "\" r=\"" + num(0.5 * r) +
                "\" fill=\"#fff\"/><text x=\"" + x + "\" y=\"" + num(py(b.pos.y) + 0.22 * r) +
                "\" font-family=\"sans-serif\" font-weight=\"bold\" font-size=\"" + num(0.62 * r) +
                "\" text-anchor=\"middle\">" + std::to_string(b.id) + "</text>";
    }
    if (b.id == lowest_) {
      balls_ += "<circle cx=\"" + x + "\" cy=\"" + y + "\" r=\"" + num(r + 6) +
                "\" fill=\"none\" stroke=\"#fff\" stroke-width=\"1.5\" stroke-dasharray=\"4 3\"/>";
    }
    if (b.id == called) {
      balls_ += "<circle cx=\"" + x + "\" cy=\"" + y + "\" r=\"" + num(r + 3) +
                "\" fill=\"none\" stroke=\"#ffd633\" stroke-width=\"2\"/>";
    }
    balls_ += "</g>\n";
  }
}

void TableSvg::caption(const std::string& text) {
  ++caption_lines_;
  caption_ +=
      "<text x=\"" + num(kRailPx) + "\" y=\"" + num(height_ + kCaptionPx * caption_lines_ - 4.0) +
      "\" font-family=\"sans-serif\" font-size=\"11\" fill=\"#222\">" + escape(text) + "</text>\n";
}

std::string TableSvg::str() const {
  const double h = height_ + kCaptionPx * caption_lines_;
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(width_) + "\" height=\"" +
       num(h) + "\" viewBox=\"0 0 " + num(width_) + " " + num(h) + "\">\n";
  s += "<rect width=\"" + num(width_) + "\" height=\"" + num(h) + "\" fill=\"#ffffff\"/>\n";
  s += "<rect width=\"" + num(width_) + "\" height=\"" + num(height_) +
       "\" rx=\"8\" fill=\"#5a3517\"/>\n";
  s += "<rect id=\"cloth\" x=\"" + num(px(0)) + "\" y=\"" + num(py(kTableLength)) + "\" width=\"" +
       num(kTableWidth * scale_) + "\" height=\"" + num(kTableLength * scale_) +
       "\" fill=\"#0f6b3a\"/>\n";
  // The head string (y = 3L/4) and the foot spot (W/2, L/4), spec §1.
  s += "<line x1=\"" + num(px(0)) + "\" y1=\"" + num(py(physics::kHeadStringY)) + "\" x2=\"" +
       num(px(kTableWidth)) + "\" y2=\"" + num(py(physics::kHeadStringY)) +
       "\" stroke=\"#ffffff\" stroke-opacity=\"0.3\"/>\n";
  s += "<ellipse cx=\"" + num(px(physics::kFootSpotX)) + "\" cy=\"" + num(py(physics::kFootSpotY)) +
       "\" rx=\"2\" ry=\"2\" fill=\"#ffffff\" opacity=\"0.5\"/>\n";
  s += heat_;
  s += zones_;
  // Pockets as ellipses, so that the only <g class="ball"> circles are balls: corner mouths
  // 0.11 m, side mouths 0.12 m wide (spec §1), centred on the corners and the long rails' middle.
  struct P {
    physics::Pocket pocket;
    double x, y, w;
  };
  const P pockets[] = {
      {physics::Pocket::kSW, 0, 0, physics::kCornerPocketWidth},
      {physics::Pocket::kW, 0, kTableLength / 2, physics::kSidePocketWidth},
      {physics::Pocket::kNW, 0, kTableLength, physics::kCornerPocketWidth},
      {physics::Pocket::kNE, kTableWidth, kTableLength, physics::kCornerPocketWidth},
      {physics::Pocket::kE, kTableWidth, kTableLength / 2, physics::kSidePocketWidth},
      {physics::Pocket::kSE, kTableWidth, 0, physics::kCornerPocketWidth}};
  for (const P& p : pockets) {
    s += "<ellipse class=\"pocket\" data-pocket=\"" + std::string(physics::pocketName(p.pocket)) +
         "\" cx=\"" + num(px(p.x)) + "\" cy=\"" + num(py(p.y)) + "\" rx=\"" +
         num(0.5 * p.w * scale_) + "\" ry=\"" + num(0.5 * p.w * scale_) + "\" fill=\"" +
         (p.pocket == called_pocket_ ? "#cc9900" : "#050505") + "\"/>\n";
  }
  s += limits_ + candidates_ + paths_ + cue_path_ + crossings_ + rests_ + balls_ + caption_ +
       "</svg>\n";
  return s;
}

}  // namespace ghostball::cli
