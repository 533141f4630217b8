// The replay viewer on ghostball-server's HTTP port: the page and its scripts (embedded in the
// binary, see assets.h) and the JSON API it reads the records through.
//
//   GET /                                       the single-page viewer
//   GET /viewer.js /motion.js /table_canvas.js  its assets
//       /panel.js /style.css
//   GET /api/matches                            every match with its games
//   GET /api/games/ID                           a game: players, states (with clocks), shots
//   GET /api/games/ID/shots/K/events            shot K (1-based, submission order) simulated
//                                               again: start table, events with every ball
//   GET /api/games/ID/shots/K/positions?t=T     every ball T s after the strike, by the C++
//                                               physics (the browser test's reference)
//
// The API opens its own SQLite connection on the server's file (WAL: reads never wait for the
// game server's writes, and the game server never waits for the viewer).
#pragma once

#include <string>

#include "server-sim/http/http_server.h"

namespace ghostball::server::viewer {

void mountViewer(http::HttpServer& web, const std::string& db_path);

}  // namespace ghostball::server::viewer
