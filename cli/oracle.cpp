#include "cli/oracle.h"

#include <zlib.h>

#include <memory>
#include <stdexcept>
#include <string_view>

#include "physics/simulator.h"
#include "physics/table_codec.h"

namespace ghostball::cli {
namespace {

// The whole file, inflated when it is gzip (zlib reads plain files through as they are).
std::string readAll(const std::string& path) {
  const std::unique_ptr<gzFile_s, int (*)(gzFile)> file(gzopen(path.c_str(), "rb"), gzclose);
  if (!file) throw std::runtime_error("cannot open " + path);
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const int n = gzread(file.get(), buffer, sizeof buffer);
    if (n < 0) {
      int code = 0;
      throw std::runtime_error(path + ": " + gzerror(file.get(), &code));
    }
    if (n == 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return text;
}

std::string_view nextField(std::string_view& line) {
  const std::size_t tab = line.find('\t');
  const std::string_view field = line.substr(0, tab);
  line = tab == std::string_view::npos ? std::string_view{} : line.substr(tab + 1);
  return field;
}

physics::TableState parseTable(std::string_view text, const std::string& where) {
  auto parsed = physics::parseTableState(text);
  if (!parsed) throw std::runtime_error(where + ": " + physics::describe(parsed.error()));
  return parsed.value();
}

OracleCase parseLine(std::string_view line, const std::string& where) {
  const std::string_view input = nextField(line);
  const std::string_view shot = nextField(line);
  const std::string_view output = nextField(line);
  if (output.empty() || !line.empty()) {
    throw std::runtime_error(where + ": want 3 tab-separated fields");
  }
  OracleCase c;
  c.input = parseTable(input, where + " (input)");
  physics::TokenReader reader(shot);
  double* params[] = {&c.shot.a, &c.shot.b, &c.shot.theta, &c.shot.phi, &c.shot.v};
  static constexpr const char* kNames[] = {"a", "b", "theta", "phi", "v"};
  for (int k = 0; k < 5; ++k) reader.readDouble(*params[k], kNames[k]);
  if (!reader.finish()) throw std::runtime_error(where + " (shot): " + describe(reader.error()));
  if (output.rfind("EXC ", 0) == 0) {
    c.exception = std::string(output.substr(4));
  } else {
    c.output = parseTable(output, where + " (output)");
  }
  return c;
}

}  // namespace

std::vector<OracleCase> readOracleFile(const std::string& path) {
  const std::string text = readAll(path);
  std::vector<OracleCase> cases;
  std::size_t start = 0;
  int line_number = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    ++line_number;
    std::string_view line(text.data() + start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (!line.empty()) {
      cases.push_back(parseLine(line, path + ":" + std::to_string(line_number)));
    }
    start = end + 1;
  }
  return cases;
}

bool bitIdentical(const physics::TableState& got, const physics::TableState& want) {
  if (got.count != want.count) return false;
  for (int k = 0; k < got.count; ++k) {
    const physics::Ball& g = got.balls[k];
    const physics::Ball& w = want.balls[k];
    if (g.id != w.id || g.state != w.state || g.pos.x != w.pos.x || g.pos.y != w.pos.y) {
      return false;
    }
  }
  return true;
}

ConformReport conformOracle(const std::vector<OracleCase>& cases) {
  ConformReport report;
  report.kind = "oracle";
  CategoryReport& cat = report.categories["oracle"];
  physics::Simulator sim;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const OracleCase& c = cases[k];
    ++cat.cases;
    ++report.total;
    physics::TableState state = c.input;
    const physics::ShotOutcome out = sim.simulate(state, c.shot);
    const std::string got_exception =
        out.ok() ? std::string() : std::string(physics::shotErrorName(out.error));
    const bool outcome_ok = got_exception == c.exception;
    cat.outcome.add(outcome_ok);
    bool ok = outcome_ok;
    if (outcome_ok && c.exception.empty()) {
      ok = bitIdentical(state, c.output);
      cat.final_state.add(ok);
      report.bit_identical.add(ok);
    }
    if (!ok) {
      report.mismatches.push_back(
          "line " + std::to_string(k + 1) +
          (outcome_ok ? ": final table differs from FastFiz's"
                      : ": outcome " + (got_exception.empty() ? "ok" : got_exception) + ", want " +
                            (c.exception.empty() ? "ok" : c.exception)));
    }
    cat.full.add(ok);
    report.matched += ok ? 1 : 0;
  }
  return report;
}

}  // namespace ghostball::cli
