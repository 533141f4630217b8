// JSON forms of the physics values, in the schema of shared/fixtures/fastfiz (README there).
#pragma once

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "physics/events.h"
#include "physics/shot_params.h"
#include "physics/simulator.h"
#include "physics/table_state.h"

namespace ghostball::cli {

struct JsonError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// {balls:[{id, state|state_int, x, y, [vx, vy, wx, wy, wz]}]} or the bare array.
physics::TableState tableStateFromJson(const nlohmann::json& j);
nlohmann::json tableStateToJson(const physics::TableState& s);

physics::ShotParams shotFromJson(const nlohmann::json& j);
nlohmann::json shotToJson(const physics::ShotParams& s);

// Fixture event form: {t, type, b1, b2, rail?, pocket?, d1, d2?}.
nlohmann::json eventToJson(const physics::Event& e);
nlohmann::json ballDataToJson(const physics::Ball& b);  // [state_int, x, y, vx, vy, wx, wy, wz]

nlohmann::json summaryToJson(const physics::ShotSummary& s);

}  // namespace ghostball::cli
