// TableState from Python: FastFiz's string both ways (byte for byte), the balls as a numpy
// structured array, the racks of spec §9.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <string>

#include "physics/ball.h"
#include "physics/rack.h"
#include "physics/rng.h"
#include "physics/table_codec.h"
#include "physics/table_state.h"
#include "python/src/bindings.h"

namespace ghostball::python {

namespace {

using physics::TableState;

// One row of TableState.balls: FastFiz's ball id and state number (spec §3), position in m.
struct BallRow {
  std::uint8_t id;
  std::uint8_t state;
  double x;
  double y;
};

py::array_t<BallRow> ballRows(const TableState& t) {
  py::array_t<BallRow> out(t.count);
  auto rows = out.mutable_unchecked<1>();
  for (int i = 0; i < t.count; ++i) {
    const physics::Ball& b = t.balls[i];
    rows(i) = BallRow{static_cast<std::uint8_t>(b.id), static_cast<std::uint8_t>(b.state), b.pos.x,
                      b.pos.y};
  }
  return out;
}

TableState parseOrRaise(const std::string& text) {
  auto parsed = physics::parseTableState(text);
  if (!parsed)
    throw py::value_error("not a FastFiz TableState: " + physics::describe(parsed.error()));
  return parsed.value();
}

TableState rack(std::uint64_t seed, const std::string& game) {
  physics::Rng rng(seed);
  if (game == "eight") return physics::rackEightBall(rng);
  if (game == "nine") return physics::rackNineBall(rng);
  throw py::value_error("game: 'eight' or 'nine', not '" + game + "'");
}

}  // namespace

void bindTable(py::module_& m) {
  PYBIND11_NUMPY_DTYPE(BallRow, id, state, x, y);
  py::class_<TableState>(m, "TableState",
                         "The balls on the table in FastFiz's vector order (spec §6: the order "
                         "decides event ties). Positions in m, origin at the SW corner.")
      .def(py::init<>(), "An empty table.")
      .def_static("from_string", &parseOrRaise, py::arg("text"),
                  "Parses FastFiz's TableState string (spec §12); ValueError on bad input.")
      .def("to_string", &physics::formatTableState,
           "FastFiz's TableState::toString, byte for byte.")
      .def_static("rack", &rack, py::arg("seed") = 0, py::arg("game") = "eight",
                  "The racked table of spec §9 ('eight' or 'nine'), dithered from `seed`.")
      .def_property_readonly("balls", &ballRows,
                             "A numpy structured array (id u1, state u1, x f8, y f8), one row "
                             "per ball in vector order (a copy).")
      .def(
          "set_ball",
          [](TableState& t, int id, int state, double x, double y) {
            if (id < 0 || id > 15) throw py::value_error("ball id: 0 to 15");
            if (state < 0 || state > 13) throw py::value_error("ball state: 0 to 13 (spec §3)");
            if (!t.setBall(static_cast<physics::BallId>(id), static_cast<physics::BallState>(state),
                           {x, y}))
              throw py::value_error("the table is full (16 balls)");
          },
          py::arg("id"), py::arg("state"), py::arg("x"), py::arg("y"),
          "FastFiz's setBall: moves ball `id` (keeping its order) or appends it.")
      .def("__len__", [](const TableState& t) { return t.count; })
      .def("__eq__", [](const TableState& a, const TableState& b) { return a == b; })
      .def("__repr__",
           [](const TableState& t) {
             return "<ghostball.TableState with " + std::to_string(t.count) + " balls>";
           })
      .def(py::pickle([](const TableState& t) { return physics::formatTableState(t); },
                      [](const std::string& s) { return parseOrRaise(s); }));
}

}  // namespace ghostball::python
