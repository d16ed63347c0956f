#include "pipeline/quality_cases.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>
#include <variant>

#include "objects/error.hpp"
#include "pipeline/json_io.hpp"
#include "pipeline/parallel.hpp"
#include "planner/contact.hpp"

namespace graspsim::pipeline {
namespace {

using nlohmann::json;

// One step of a path into the document: an object key or an array index.
using PathStep = std::variant<std::string, std::size_t>;

// Finds the 1-based line of the value at `path` in JSON text that already parsed, by scanning the text's
// structure (strings, nesting). Returns 0 if not found.
class LineLocator {
 public:
  explicit LineLocator(const std::string& text) : text_(text) {}

  int line_of(const std::vector<PathStep>& path) const {
    std::size_t pos = skip_space(0);
    for (const PathStep& step : path) {
      if (pos >= text_.size()) return 0;
      const char open = text_[pos];
      if (const auto* index = std::get_if<std::size_t>(&step)) {
        if (open != '[') return 0;
        pos = skip_space(pos + 1);
        for (std::size_t i = 0; i < *index; ++i) {
          pos = skip_space(skip_value(pos));
          if (pos >= text_.size() || text_[pos] != ',') return 0;
          pos = skip_space(pos + 1);
        }
      } else {
        if (open != '{') return 0;
        const std::string& key = std::get<std::string>(step);
        pos = skip_space(pos + 1);
        bool found = false;
        while (pos < text_.size() && text_[pos] == '"') {
          const std::size_t key_end = skip_value(pos);
          const json name = json::parse(text_.substr(pos, key_end - pos), nullptr, false);
          pos = skip_space(key_end);
          if (pos >= text_.size() || text_[pos] != ':') return 0;
          pos = skip_space(pos + 1);
          if (name.is_string() && name.get<std::string>() == key) {
            found = true;
            break;
          }
          pos = skip_space(skip_value(pos));
          if (pos < text_.size() && text_[pos] == ',') pos = skip_space(pos + 1);
        }
        if (!found) return 0;
      }
    }
    return 1 + static_cast<int>(std::count(text_.begin(), text_.begin() + static_cast<long>(pos), '\n'));
  }

 private:
  std::size_t skip_space(std::size_t pos) const {
    while (pos < text_.size() && (text_[pos] == ' ' || text_[pos] == '\n' || text_[pos] == '\r' || text_[pos] == '\t'))
      ++pos;
    return pos;
  }
  // Position just past the value starting at pos (the text is valid JSON).
  std::size_t skip_value(std::size_t pos) const {
    if (pos >= text_.size()) return pos;
    if (text_[pos] == '"') {
      for (++pos; pos < text_.size(); ++pos) {
        if (text_[pos] == '\\') ++pos;
        else if (text_[pos] == '"') return pos + 1;
      }
      return pos;
    }
    if (text_[pos] == '[' || text_[pos] == '{') {
      int depth = 0;
      for (; pos < text_.size(); ++pos) {
        const char c = text_[pos];
        if (c == '"') {
          pos = skip_value(pos) - 1;
        } else if (c == '[' || c == '{') {
          ++depth;
        } else if (c == ']' || c == '}') {
          if (--depth == 0) return pos + 1;
        }
      }
      return pos;
    }
    while (pos < text_.size() && std::string_view(",]} \n\r\t").find(text_[pos]) == std::string_view::npos) ++pos;
    return pos;
  }
  const std::string& text_;
};

// Reads and checks one case; every error names the case, the key and what is wrong.
class CaseReader {
 public:
  CaseReader(const std::string& path, const LineLocator& locator, std::optional<std::size_t> case_index)
      : path_(path), locator_(locator) {
    if (case_index) base_.push_back(*case_index);
  }

  // Where a value sits in the case: keys and indices, turned into a PathStep list only when an error is reported
  // (reading 10,000 cases must not allocate a path per number).
  using Step = std::variant<const char*, std::size_t>;
  using Where = std::initializer_list<Step>;

  [[noreturn]] void fail(Where where, const std::string& what, std::optional<std::size_t> element = {}) const {
    std::vector<PathStep> steps;
    for (const Step& step : where) {
      if (const auto* key = std::get_if<const char*>(&step)) steps.emplace_back(std::string(*key));
      else steps.emplace_back(std::get<std::size_t>(step));
    }
    if (element) steps.emplace_back(*element);
    std::vector<PathStep> full = base_;
    full.insert(full.end(), steps.begin(), steps.end());
    std::string name;
    for (const PathStep& step : steps) {
      // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on a chained operator+ here.
      if (const auto* key = std::get_if<std::string>(&step)) name.append(name.empty() ? "" : ".").append(*key);
      else name.append("[").append(std::to_string(std::get<std::size_t>(step))).append("]");
    }
    std::string prefix = base_.empty() ? "" : "case " + std::to_string(std::get<std::size_t>(base_[0])) + ": ";
    if (!name.empty()) prefix += name + ": ";
    throw InputError(path_, prefix + what, locator_.line_of(full));
  }

  double number(const json& value, Where where, std::optional<std::size_t> element = {}) const {
    if (!value.is_number()) fail(where, "expected a number, got " + value.dump(), element);
    const double x = value.get<double>();
    if (!std::isfinite(x)) fail(where, "not a finite number", element);
    return x;
  }

  Eigen::VectorXd vector(const json& value, std::size_t size, Where where) const {
    if (!value.is_array()) fail(where, "expected an array of " + std::to_string(size) + " numbers");
    if (value.size() != size)
      fail(where, "expected " + std::to_string(size) + " numbers, got " + std::to_string(value.size()));
    Eigen::VectorXd v(static_cast<Eigen::Index>(size));
    for (std::size_t i = 0; i < size; ++i) v[static_cast<Eigen::Index>(i)] = number(value[i], where, i);
    return v;
  }

  // Returns the primitive wrenches of the case; its force-limited keys, if any, go to force_limited.
  Eigen::Matrix<double, 6, Eigen::Dynamic> wrenches(const json& c, std::optional<ForceLimitedCase>& force_limited) const {
    if (!c.is_object()) fail({}, "a case must be an object with \"contacts\" or \"wrenches\"");
    const bool has_contacts = c.contains("contacts"), has_wrenches = c.contains("wrenches");
    if (has_contacts == has_wrenches) fail({}, "a case needs exactly one of \"contacts\" and \"wrenches\"");
    if (has_wrenches) {
      for (const char* key : {"max_normal_force", "test_wrenches"})
        if (c.contains(key)) fail({key}, "needs \"contacts\" (force limits apply to contacts, not to wrenches)");
      const json& list = c["wrenches"];
      if (!list.is_array()) fail({"wrenches"}, "expected an array of wrenches [fx,fy,fz,tx,ty,tz]");
      if (list.empty()) fail({"wrenches"}, "needs at least 1 wrench");
      Eigen::Matrix<double, 6, Eigen::Dynamic> W(6, static_cast<Eigen::Index>(list.size()));
      for (std::size_t j = 0; j < list.size(); ++j)
        W.col(static_cast<Eigen::Index>(j)) = vector(list[j], 6, {"wrenches", j});
      return W;
    }

    WrenchSettings settings;
    if (c.contains("cone_edges")) {
      const double m = number(c["cone_edges"], {"cone_edges"});
      if (m != std::floor(m)) fail({"cone_edges"}, "must be an integer");
      if (m < 3) fail({"cone_edges"}, "must be at least 3, got " + c["cone_edges"].dump());
      if (m > 1000) fail({"cone_edges"}, "must be at most 1000, got " + c["cone_edges"].dump());
      settings.cone_edges = static_cast<int>(m);
    }
    if (c.contains("center")) settings.center = vector(c["center"], 3, {"center"});
    if (c.contains("torque_scale")) {
      settings.torque_scale = number(c["torque_scale"], {"torque_scale"});
      if (!(settings.torque_scale > 0.0)) fail({"torque_scale"}, "must be positive");
    }
    const json& list = c["contacts"];
    if (!list.is_array()) fail({"contacts"}, "expected an array of contacts");
    if (list.empty()) fail({"contacts"}, "needs at least 1 contact");
    std::vector<Contact> contacts(list.size());
    for (std::size_t k = 0; k < list.size(); ++k) {
      const json& item = list[k];
      Contact& contact = contacts[k];
      if (!item.is_object()) fail({"contacts", k}, "a contact must be an object");
      for (const char* key : {"position", "normal"})
        if (!item.contains(key)) fail({"contacts", k}, std::string("missing \"") + key + "\"");
      contact.position = vector(item["position"], 3, {"contacts", k, "position"});
      const Eigen::Vector3d normal = vector(item["normal"], 3, {"contacts", k, "normal"});
      if (!(normal.norm() > 1e-12)) fail({"contacts", k, "normal"}, "zero vector (a normal must be nonzero)");
      contact.normal = normal.normalized();
      if (item.contains("friction")) {
        contact.friction = number(item["friction"], {"contacts", k, "friction"});
        if (contact.friction < 0.0) fail({"contacts", k, "friction"}, "must be >= 0, got " + item["friction"].dump());
      }
      if (item.contains("model")) {
        const json& model = item["model"];
        const std::optional<ContactModel> parsed =
            model.is_string() ? contact_model_from_string(model.get<std::string>()) : std::nullopt;
        if (!parsed)
          fail({"contacts", k, "model"},
               "unknown contact model " + model.dump() + " (expected \"frictionless\", \"point\" or \"soft\")");
        contact.model = *parsed;
      }
      // Soft fingers without an explicit value: torsional friction 0.1 mu torque_scale (a tenth of the friction
      // torque at the torque scale), which keeps J invariant when the object and torque_scale scale together.
      contact.torsional_friction = 0.1 * contact.friction * settings.torque_scale;
      if (item.contains("torsional_friction")) {
        contact.torsional_friction = number(item["torsional_friction"], {"contacts", k, "torsional_friction"});
        if (contact.torsional_friction < 0.0)
          fail({"contacts", k, "torsional_friction"}, "must be >= 0, got " + item["torsional_friction"].dump());
      }
    }
    force_limited = force_limits(c, contacts, settings);
    return primitive_wrenches(contacts, settings);
  }

  // "max_normal_force" (a number for every contact, or a key of each contact, which wins) and "test_wrenches"
  // ([fx,fy,fz,tx,ty,tz] about center, physical units). nullopt when the case has neither.
  std::optional<ForceLimitedCase> force_limits(const json& c, const std::vector<Contact>& contacts,
                                               const WrenchSettings& settings) const {
    const json& list = c["contacts"];
    bool any_limit = c.contains("max_normal_force");
    for (const json& item : list) any_limit = any_limit || item.contains("max_normal_force");
    if (!any_limit) {
      if (c.contains("test_wrenches")) fail({"test_wrenches"}, "needs \"max_normal_force\" (case or contacts)");
      return std::nullopt;
    }
    auto limit = [&](const json& value, Where where) {
      const double f = number(value, where);
      if (f < 0.0) fail(where, "must be >= 0, got " + value.dump());
      return f;
    };
    std::optional<double> shared;
    if (c.contains("max_normal_force")) shared = limit(c["max_normal_force"], {"max_normal_force"});
    ForceLimitedCase out;
    out.contacts = contacts;
    out.cone_edges = settings.cone_edges;
    out.center = settings.center;
    for (std::size_t k = 0; k < list.size(); ++k) {
      if (list[k].contains("max_normal_force"))
        out.max_normal_force.push_back(limit(list[k]["max_normal_force"], {"contacts", k, "max_normal_force"}));
      else if (shared)
        out.max_normal_force.push_back(*shared);
      else
        fail({"contacts", k}, "missing \"max_normal_force\" (other contacts have one, the case none)");
    }
    if (c.contains("test_wrenches")) {
      const json& tests = c["test_wrenches"];
      if (!tests.is_array()) fail({"test_wrenches"}, "expected an array of wrenches [fx,fy,fz,tx,ty,tz]");
      for (std::size_t j = 0; j < tests.size(); ++j) out.test_wrenches.push_back(vector(tests[j], 6, {"test_wrenches", j}));
    }
    return out;
  }

 private:
  const std::string& path_;
  const LineLocator& locator_;
  std::vector<PathStep> base_;
};

}  // namespace

QualityCases read_quality_cases(const std::string& text, const std::string& path) {
  const json document = parse_json(text, path);
  const LineLocator locator(text);
  QualityCases out;
  out.batch = document.is_array();
  if (out.batch) {
    if (document.empty()) throw InputError(path, "holds an empty array: expected one case or an array of cases", 1);
    out.cases.reserve(document.size());
    out.force_limited.resize(document.size());
    for (std::size_t i = 0; i < document.size(); ++i)
      out.cases.push_back(CaseReader(path, locator, i).wrenches(document[i], out.force_limited[i]));
  } else {
    out.force_limited.resize(1);
    out.cases.push_back(CaseReader(path, locator, std::nullopt).wrenches(document, out.force_limited[0]));
  }
  return out;
}

std::vector<Quality> evaluate_quality_cases(std::span<const WrenchMatrix> cases, int jobs) {
  std::vector<Quality> results(cases.size());
  // At least 8 cases a thread: below that, starting a thread costs more than the cases.
  for_each_index(cases.size(), worker_count(jobs, cases.size() / 8),
                 [&](std::size_t i) { results[i] = evaluate_wrenches(cases[i]); });
  return results;
}

}  // namespace graspsim::pipeline
