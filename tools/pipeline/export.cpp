#include "pipeline/export.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string_view>
#include <vector>

#include "objects/error.hpp"
#include "pipeline/json_io.hpp"
#include "pipeline/results_file.hpp"

namespace graspsim::pipeline {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using Row = std::map<std::string, json>;

const json& at_or_null(const json& j, const char* key) {
  static const json null_value;
  if (!j.is_object()) return null_value;
  const auto it = j.find(key);
  return it == j.end() ? null_value : *it;
}

// prefix + suffix, built piecewise (GCC 12 warns falsely, -Wrestrict, on chained operator+ of strings).
std::string joined(const std::string& prefix, std::string_view suffix) {
  std::string s = prefix;
  s.append(suffix);
  return s;
}

void put_pose(Row& row, const std::string& prefix, const json& pose) {
  const json& p = at_or_null(pose, "position");
  const json& q = at_or_null(pose, "quaternion_wxyz");
  const char* names[] = {"px", "py", "pz", "qw", "qx", "qy", "qz"};
  for (int k = 0; k < 7; ++k) {
    const json& source = k < 3 ? p : q;
    const std::size_t index = static_cast<std::size_t>(k < 3 ? k : k - 3);
    row[joined(prefix, joined("_", names[k]))] = source.is_array() && index < source.size() ? source[index] : json();
  }
}

// The fixed columns, in order (contacts, parameters and joints follow).
const std::vector<std::string>& fixed_columns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> c = {"id", "scenario", "trial", "grasp_type", "source", "seed", "scenario_file", "mode",
                                  "force_closure", "J", "J_unbounded", "epsilon", "outcome", "agrees",
                                  "held_after_lift", "held_after_gravity", "held_after_shake", "slip_m",
                                  "rotation_deg", "max_penetration_m", "drop_reason", "drop_time_s", "sim_time_s"};
    for (const char* prefix : {"palm_O", "object_W"})
      for (const char* n : {"px", "py", "pz", "qw", "qx", "qy", "qz"}) c.push_back(joined(prefix, joined("_", n)));
    return c;
  }();
  return columns;
}

struct Table {
  std::vector<std::string> columns;
  std::vector<Row> rows;
};

Table read_table(const std::string& dir) {
  const std::string path = (fs::path(dir) / "results.jsonl").string();
  if (!fs::exists(path)) throw InputError(dir, "holds no results.jsonl");
  Table table;
  std::size_t max_contacts = 0;
  std::set<std::string> params;
  std::vector<std::string> joints;
  for (const ResultsRecord& record : read_results_records(path, false)) {
    const json& r = record.value;
    Row row;
    for (const char* key : {"scenario", "trial", "grasp_type", "source", "seed", "scenario_file", "outcome", "agrees",
                            "sim_time_s"})
      row[key] = at_or_null(r, key);
    row["id"] = r.contains("id") ? r["id"] : json(joined(joined(record.scenario, "/"), std::to_string(record.trial)));
    const json& predicted = at_or_null(r, "predicted");
    for (const char* key : {"force_closure", "J", "J_unbounded", "epsilon"}) row[key] = at_or_null(predicted, key);
    const json& observed = at_or_null(r, "observed");
    for (const char* key : {"held_after_lift", "held_after_gravity", "held_after_shake", "slip_m", "rotation_deg",
                            "max_penetration_m", "drop_reason", "drop_time_s"})
      row[key] = at_or_null(observed, key);
    const json& rerun = at_or_null(r, "rerun");
    row["mode"] = at_or_null(rerun, "mode");
    put_pose(row, "palm_O", at_or_null(rerun, "palm_pose_O"));
    put_pose(row, "object_W", at_or_null(rerun, "object_pose_W"));
    const json& contacts = at_or_null(predicted, "contacts");
    if (contacts.is_array()) {
      max_contacts = std::max(max_contacts, contacts.size());
      for (std::size_t k = 0; k < contacts.size(); ++k) {
        const std::string c = joined(joined("c", std::to_string(k)), "_");
        row[c + "part"] = at_or_null(contacts[k], "part");
        const json& p = at_or_null(contacts[k], "position");
        const json& n = at_or_null(contacts[k], "normal");
        for (std::size_t d = 0; d < 3; ++d) {
          const std::string axis(1, "xyz"[d]);
          row[joined(c, joined("p", axis))] = p.is_array() && d < p.size() ? p[d] : json();
          row[joined(c, joined("n", axis))] = n.is_array() && d < n.size() ? n[d] : json();
        }
        row[c + "friction"] = at_or_null(contacts[k], "friction");
      }
    }
    if (const json& gp = at_or_null(rerun, "grasp_parameters"); gp.is_object())
      for (const auto& [name, value] : gp.items()) params.insert(name), row[joined("param_", name)] = value;
    if (const json& q = at_or_null(rerun, "joints"); q.is_object())
      for (const auto& [name, value] : q.items()) {
        if (std::find(joints.begin(), joints.end(), name) == joints.end()) joints.push_back(name);
        row[joined("q_", name)] = value;
      }
    table.rows.push_back(std::move(row));
  }
  if (table.rows.empty()) throw InputError(path, "holds no trial record");
  table.columns = fixed_columns();
  for (std::size_t k = 0; k < max_contacts; ++k) {
    const std::string c = joined(joined("c", std::to_string(k)), "_");
    for (const char* n : {"part", "px", "py", "pz", "nx", "ny", "nz", "friction"}) table.columns.push_back(joined(c, n));
  }
  for (const std::string& p : params) table.columns.push_back(joined("param_", p));
  for (const std::string& j : joints) table.columns.push_back(joined("q_", j));
  return table;
}

std::string csv_field(const json& v) {
  if (v.is_null()) return "";
  if (!v.is_string()) return v.dump();
  const std::string s = v.get<std::string>();
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string quoted = "\"";
  for (char ch : s) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return quoted.append("\"");
}

std::string csv_text(const Table& table) {
  std::string text;
  for (std::size_t c = 0; c < table.columns.size(); ++c) text.append(c ? "," : "").append(table.columns[c]);
  text += "\n";
  for (const Row& row : table.rows) {
    for (std::size_t c = 0; c < table.columns.size(); ++c) {
      const auto it = row.find(table.columns[c]);
      if (c) text += ",";
      if (it != row.end()) text += csv_field(it->second);
    }
    text += "\n";
  }
  return text;
}

enum class ColumnKind { number, boolean, text };

ColumnKind kind_of(const Table& table, const std::string& column) {
  bool numbers = true, booleans = true;
  for (const Row& row : table.rows) {
    const auto it = row.find(column);
    if (it == row.end() || it->second.is_null()) continue;
    numbers = numbers && it->second.is_number();
    booleans = booleans && it->second.is_boolean();
  }
  return booleans ? ColumnKind::boolean : numbers ? ColumnKind::number : ColumnKind::text;
}

// Owns an HDF5 handle; closes it with its own close function.
struct H5Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  ~H5Handle() {
    if (id >= 0) close(id);
  }
};

void check(hid_t id_or_status, const std::string& path, const std::string& what) {
  if (id_or_status < 0) throw InputError(path, "HDF5: cannot " + what);
}

void write_hdf5(const Table& table, const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors come back as statuses, reported with the file's name
  H5Handle file{H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose};
  check(file.id, path, "create the file");
  H5Handle group{H5Gcreate2(file.id, "trials", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
  check(group.id, path, "create /trials");
  const hsize_t n = table.rows.size();
  H5Handle space{H5Screate_simple(1, &n, nullptr), H5Sclose};
  H5Handle text_type{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(text_type.id, H5T_VARIABLE);
  H5Tset_cset(text_type.id, H5T_CSET_UTF8);
  for (const std::string& column : table.columns) {
    const ColumnKind kind = kind_of(table, column);
    const hid_t file_type = kind == ColumnKind::number    ? H5T_IEEE_F64LE
                            : kind == ColumnKind::boolean ? H5T_STD_I8LE
                                                          : text_type.id;
    H5Handle data{H5Dcreate2(group.id, column.c_str(), file_type, space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                  H5Dclose};
    check(data.id, path, "create dataset " + column);
    herr_t status = 0;
    if (kind == ColumnKind::number) {
      std::vector<double> values;
      for (const Row& row : table.rows) {
        const auto it = row.find(column);
        values.push_back(it != row.end() && it->second.is_number() ? it->second.get<double>() : std::nan(""));
      }
      status = H5Dwrite(data.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    } else if (kind == ColumnKind::boolean) {
      std::vector<std::int8_t> values;
      for (const Row& row : table.rows) {
        const auto it = row.find(column);
        values.push_back(it != row.end() && it->second.is_boolean() ? std::int8_t(it->second.get<bool>()) : -1);
      }
      status = H5Dwrite(data.id, H5T_NATIVE_INT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    } else {
      std::vector<std::string> strings;
      for (const Row& row : table.rows) {
        const auto it = row.find(column);
        strings.push_back(it == row.end() || it->second.is_null() ? ""
                          : it->second.is_string()                ? it->second.get<std::string>()
                                                                  : it->second.dump());
      }
      std::vector<const char*> pointers;
      for (const std::string& s : strings) pointers.push_back(s.c_str());
      status = H5Dwrite(data.id, text_type.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data());
    }
    check(status, path, "write dataset " + column);
  }
  const hsize_t ncol = table.columns.size();
  H5Handle column_space{H5Screate_simple(1, &ncol, nullptr), H5Sclose};
  H5Handle attribute{H5Acreate2(group.id, "columns", text_type.id, column_space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  check(attribute.id, path, "create the columns attribute");
  std::vector<const char*> names;
  for (const std::string& c : table.columns) names.push_back(c.c_str());
  check(H5Awrite(attribute.id, text_type.id, names.data()), path, "write the columns attribute");
}

}  // namespace

int export_results(const std::string& dir, ExportFormat format, const std::string& out) {
  check_output_file(out, "--out");
  const Table table = read_table(dir);
  if (format == ExportFormat::csv) {
    write_text_atomically(out, csv_text(table));
  } else {
    // Written beside and renamed into place, so a failed export never leaves a broken file.
    const std::string temporary = out + ".tmp";
    write_hdf5(table, temporary);
    std::error_code ec;
    fs::rename(temporary, out, ec);
    if (ec) throw InputError(out, "cannot write: " + ec.message());
  }
  return static_cast<int>(table.rows.size());
}

}  // namespace graspsim::pipeline
