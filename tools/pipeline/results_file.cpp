#include "pipeline/results_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "objects/error.hpp"
#include "pipeline/json_io.hpp"

namespace graspsim::pipeline {

using json = nlohmann::json;

LineAppender::LineAppender(std::string path) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError(path_, std::string("cannot open for appending: ") + std::strerror(errno));
}

LineAppender::~LineAppender() {
  if (fd_ >= 0) ::close(fd_);
}

void LineAppender::append(const std::string& line) {
  const std::string whole = line + "\n";
  // One write for the whole line: with O_APPEND it lands at the end in one piece. A short write (a full disk)
  // is an error, not retried, so no line is ever spliced from two writes.
  const ssize_t n = ::write(fd_, whole.data(), whole.size());
  if (n != static_cast<ssize_t>(whole.size()))
    throw std::runtime_error(path_ + ": cannot append a line: " + (n < 0 ? std::strerror(errno) : "short write"));
  ::fdatasync(fd_);
}

namespace {

struct NumberedLine {
  int number;
  std::string text;
};

std::vector<NumberedLine> whole_lines(const std::string& path, bool truncate_partial) {
  std::vector<NumberedLine> lines;
  if (!std::filesystem::exists(path)) return lines;
  const std::string text = read_text(path);
  std::size_t begin = 0;
  int number = 1;
  for (std::size_t end; (end = text.find('\n', begin)) != std::string::npos; begin = end + 1, ++number)
    if (end > begin) lines.push_back({number, text.substr(begin, end - begin)});
  if (begin < text.size() && truncate_partial) {
    // The interrupted line's bytes go; the whole lines before it stay as they are.
    std::error_code ec;
    std::filesystem::resize_file(path, begin, ec);
    if (ec) throw InputError(path, "cannot drop the partial last line: " + ec.message());
  }
  return lines;
}

}  // namespace

TrialRun trial_run_from_json(const json& record) {
  auto number = [](const json& v) { return v.is_null() ? std::nan("") : v.get<double>(); };
  TrialRun run;
  TrialResult& r = run.result;
  const json& o = record.at("observed");
  r.held_after_lift = o.at("held_after_lift").get<bool>();
  r.held_after_gravity = o.at("held_after_gravity").get<bool>();
  r.held_after_shake = o.at("held_after_shake").get<bool>();
  r.slip_m = number(o.at("slip_m"));
  r.rotation_deg = number(o.at("rotation_deg"));
  r.max_penetration_m = number(o.at("max_penetration_m"));
  if (!o.at("drop_reason").is_null()) r.drop_reason = o.at("drop_reason").get<std::string>();
  r.drop_time_s = o.at("drop_time_s").is_null() ? -1.0 : o.at("drop_time_s").get<double>();
  r.object_lift_m = o.at("object_lift_m").get<double>();
  r.sim_time_s = record.at("sim_time_s").get<double>();
  r.steps = record.at("steps").get<long>();
  if (const auto f = record.find("physics_failure"); f != record.end())
    r.physics_failure = PhysicsFailure{f->at("reason").get<std::string>(), f->at("phase").get<std::string>(),
                                       f->at("time_s").get<double>(), number(f->at("value")),
                                       f->at("limit").get<double>()};
  if (const auto w = record.find("wall_time_s"); w != record.end()) run.wall_s = w->get<double>();
  // What the statistics read of the force-limited comparison and the test phases.
  run.ran = record.value("outcome", "") != "beyond_hand_strength";
  r.held_after_torque = o.value("held_after_torque", false);
  r.held_after_weak_probe = o.value("held_after_weak_probe", false);
  if (const auto e = o.find("ended_phase"); e != o.end() && e->is_string()) r.ended_phase = e->get<std::string>();
  r.grip_short_of_strength = o.value("grip_short_of_target", false);
  if (const auto e = o.find("execution"); e != o.end() && e->is_object() && e->at("min_resisted_scale").is_number())
    run.execution_scale = e->at("min_resisted_scale").get<double>();
  if (const auto probes = o.find("breakaway"); probes != o.end() && probes->is_array())
    for (const json& p : *probes) {
      BreakawayProbe b;
      const json& d = p.at("direction_palm");
      b.direction_P = Eigen::Vector3d(d.at(0).get<double>(), d.at(1).get<double>(), d.at(2).get<double>());
      b.breakaway_weights = number(p.at("breakaway_weights"));
      b.gave_way = p.at("gave_way").get<bool>();
      r.breakaway.push_back(b);
    }
  if (const auto phases = o.find("phases"); phases != o.end())
    for (const json& p : *phases) {
      PhaseObservation phase;
      phase.name = p.at("name").get<std::string>();
      phase.ran = p.at("ran").get<bool>();
      phase.held = p.at("held").get<bool>();
      r.phases.push_back(phase);
    }
  return run;
}

ExecutionReport execution_from_json(const json& record) {
  ExecutionReport e;
  const json& o = record.at("observed");
  const auto found = o.find("execution");
  if (found == o.end() || !found->is_object()) return e;
  const json& x = *found;
  // A distance written as null was infinite (a finger that touched nothing).
  const auto number = [](const json& v) {
    return v.is_null() ? std::numeric_limits<double>::infinity() : v.get<double>();
  };
  const auto numbers = [&](const json& a) {
    std::vector<double> v;
    for (const json& n : a) v.push_back(number(n));
    return v;
  };
  e.measured = true;
  e.planned_distance_m = numbers(x.at("planned_distance_m"));
  e.max_planned_distance_m = number(x.at("max_planned_distance_m"));
  e.contacts_within_tolerance = x.at("contacts_within_tolerance").get<bool>();
  e.object_offset_m = x.value("object_offset_m", 0.0);
  e.unplanned_links = x.at("unplanned_links").get<std::vector<std::string>>();
  e.unplanned_force_share = x.at("unplanned_force_share").get<double>();
  e.total_normal_force_n = x.at("total_normal_force_n").get<double>();
  e.resisted_scale = numbers(x.at("resisted_scale"));
  e.min_resisted_scale = x.at("min_resisted_scale").is_null() ? 0.0 : x.at("min_resisted_scale").get<double>();
  if (const auto g = x.find("grip_delivered_ratio"); g != x.end()) e.grip_delivered_ratio = numbers(*g);
  if (const auto g = x.find("min_grip_delivered_ratio"); g != x.end() && g->is_number())
    e.min_grip_delivered_ratio = g->get<double>();
  e.grip_within_tolerance = x.value("grip_within_tolerance", false);
  return e;
}

std::vector<std::string> read_whole_lines(const std::string& path, bool truncate_partial) {
  std::vector<std::string> lines;
  for (NumberedLine& line : whole_lines(path, truncate_partial)) lines.push_back(std::move(line.text));
  return lines;
}

std::vector<ResultsRecord> read_results_records(const std::string& path, bool truncate_partial) {
  std::vector<ResultsRecord> records;
  for (NumberedLine& line : whole_lines(path, truncate_partial)) {
    ResultsRecord record;
    record.line_number = line.number;
    const auto bad = [&](const std::string& what) { return InputError(path, "not a trial record: " + what, line.number); };
    try {
      record.value = json::parse(line.text);
      const json& value = record.value;
      if (!value.is_object()) throw bad("a JSON object per line expected");
      if (!value.contains("scenario") || !value["scenario"].is_string()) throw bad("'scenario' must be a name");
      // Unsigned only: a negative or fractional index would wrap or overflow when converted.
      if (!value.contains("trial") || !value["trial"].is_number_unsigned())
        throw bad("'trial' must be a whole number >= 0");
      if (!value.contains("scenario_file") || !value["scenario_file"].is_string())
        throw bad("'scenario_file' must be a path");
      if (!value.contains("agrees") || !(value["agrees"].is_boolean() || value["agrees"].is_null()))
        throw bad("'agrees' must be true, false or null");
      if (!value.contains("steps") || !value["steps"].is_number_integer())
        throw bad("'steps' must be a whole number");
      trial_run_from_json(value);
      execution_from_json(value);
      record.scenario = value["scenario"].get<std::string>();
      record.trial = value["trial"].get<std::size_t>();
    } catch (const json::exception& e) {
      throw bad(e.what());
    }
    record.line = std::move(line.text);
    records.push_back(std::move(record));
  }
  return records;
}

}  // namespace graspsim::pipeline
