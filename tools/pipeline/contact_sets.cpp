#include "pipeline/contact_sets.hpp"

#include <algorithm>
#include <limits>
#include <sstream>

#include "planner/planning.hpp"

namespace graspsim::pipeline {
namespace {

const ContactSetQuality* find_set(const std::vector<ContactSetQuality>& sets, const std::string& name) {
  const auto it = std::find_if(sets.begin(), sets.end(), [&](const ContactSetQuality& s) { return s.name == name; });
  return it == sets.end() ? nullptr : &*it;
}

// J as a number to order by: unbounded above every bounded J; not force closure has none.
std::optional<double> ordering_J(const Quality& q) {
  if (!q.force_closure) return std::nullopt;
  if (q.J_unbounded) return std::numeric_limits<double>::infinity();
  return q.J;
}

std::string describe(const ContactSetQuality& s) {
  std::ostringstream out;
  out << s.name << ": ";
  if (!s.quality.force_closure) out << "not force closure";
  else if (s.quality.J_unbounded) out << "J unbounded";
  else out << "J " << s.quality.J.value_or(0.0);
  return out.str();
}

}  // namespace

std::vector<ContactSetQuality> evaluate_contact_sets(const ObjectModel& object, const std::vector<ContactSet>& sets,
                                                     double friction) {
  const WrenchSettings settings = planning_wrench_settings(object.virtual_primitive.primitive, 8);
  std::vector<ContactSetQuality> out;
  for (const ContactSet& set : sets) {
    std::vector<Contact> contacts = set.contacts;
    for (Contact& c : contacts) c.friction = friction;
    out.push_back({set.name, evaluate_quality(contacts, settings)});
  }
  return out;
}

std::vector<ContactSetCheck> check_contact_sets(const Expectations& expect, const std::vector<ContactSetQuality>& sets) {
  std::vector<ContactSetCheck> checks;
  for (const auto& [name, want] : expect.force_closure) {
    const ContactSetQuality* s = find_set(sets, name);
    checks.push_back({"force_closure " + name + (want ? " true" : " false"), s && s->quality.force_closure == want,
                      s ? describe(*s) : "no contact set '" + name + "'"});
  }
  if (!expect.J_order.empty()) {
    bool passed = true;
    std::string detail;
    std::optional<double> previous;
    for (const std::string& name : expect.J_order) {
      const ContactSetQuality* s = find_set(sets, name);
      const std::optional<double> J = s ? ordering_J(s->quality) : std::nullopt;
      passed = passed && J && (!previous || *J > *previous);
      previous = J;
      if (!detail.empty()) detail += " < ";
      detail += s ? describe(*s) : "no contact set '" + name + "'";
    }
    std::string what = "j_order";
    for (const std::string& name : expect.J_order) what.append(" ").append(name);
    checks.push_back({what, passed, detail});
  }
  return checks;
}

nlohmann::json contact_sets_json(const std::vector<ContactSetQuality>& sets) {
  nlohmann::json out = nlohmann::json::array();
  auto number = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  for (const ContactSetQuality& s : sets) {
    const Quality& q = s.quality;
    out.push_back({{"name", s.name}, {"force_closure", q.force_closure}, {"J", number(q.J)},
                   {"J_unbounded", q.J_unbounded}, {"epsilon", number(q.epsilon)},
                   {"PQ_over_PO", q.PQ && q.PO > 0.0 ? nlohmann::json(*q.PQ / q.PO) : nlohmann::json(nullptr)}});
  }
  return out;
}

}  // namespace graspsim::pipeline
