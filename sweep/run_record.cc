#include "sweep/run_record.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "report/atomic_write.h"

namespace ukemi {

std::string RunRecordJson(const RunRecord& r) {
  nlohmann::ordered_json j;
  j["sweep_id"] = r.sweep_id;
  j["scenario"] = r.scenario;
  j["index"] = r.index;
  j["runs"] = r.runs;
  j["values"] = nlohmann::ordered_json::array();
  for (size_t i = 0; i < r.values.size(); ++i) {
    nlohmann::ordered_json v;
    v["key"] = r.keys[i];
    v["text"] = r.values[i].text;
    v["si"] = std::isfinite(r.values[i].si) ? nlohmann::ordered_json(r.values[i].si) : nullptr;
    v["unit"] = r.units[i];
    j["values"].push_back(v);
  }
  j["exit_code"] = r.exit_code;
  j["passed"] = r.passed;
  j["messages"] = r.messages;
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

void WriteRunRecord(const std::string& path, const RunRecord& r) {
  WriteFileAtomically(path, RunRecordJson(r));
}

std::optional<RunRecord> ReadRunRecord(const std::string& path, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = "cannot read " + path;
    return std::nullopt;
  }
  std::stringstream text;
  text << in.rdbuf();
  try {
    const nlohmann::json j = nlohmann::json::parse(text.str());
    RunRecord r;
    r.sweep_id = j.at("sweep_id").get<std::string>();
    r.scenario = j.at("scenario").get<std::string>();
    r.index = j.at("index").get<size_t>();
    r.runs = j.at("runs").get<size_t>();
    for (const nlohmann::json& v : j.at("values")) {
      r.keys.push_back(v.at("key").get<std::string>());
      r.units.push_back(v.at("unit").get<std::string>());
      const nlohmann::json& si = v.at("si");
      r.values.push_back(
          {v.at("text").get<std::string>(),
           si.is_number() ? si.get<double>() : std::numeric_limits<double>::quiet_NaN()});
    }
    r.exit_code = j.at("exit_code").get<int>();
    r.passed = j.at("passed").get<bool>();
    r.messages = j.value("messages", "");
    if (r.index >= r.runs) throw std::runtime_error("index out of range");
    return r;
  } catch (const std::exception& e) {
    error = path + ": not a run record: " + e.what();
    return std::nullopt;
  }
}

}  // namespace ukemi
