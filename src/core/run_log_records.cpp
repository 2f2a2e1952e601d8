#include "core/run_log_records.hpp"

#include <fstream>
#include <iterator>
#include <limits>

#include "core/errors.hpp"
#include "core/jsonl_log.hpp"

namespace laylearn {
namespace {

using ojson = nlohmann::ordered_json;

const ojson& key_of(const ojson& j, const char* key, const std::string& where,
                    const std::string& expected) {
  const auto it = j.find(key);
  if (it == j.end()) throw InputError(where, key, expected, "none");
  return *it;
}

// A logged number: JSON writes NaN as null.
double number_at(const ojson& j, const char* key, const std::string& where) {
  const ojson& v = key_of(j, key, where, "a number");
  if (v.is_number()) return v.get<double>();
  if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
  throw InputError(where, key, "a number", v.dump().substr(0, 80));
}

std::int64_t whole_number_at(const ojson& j, const char* key, const std::string& where) {
  const ojson& v = key_of(j, key, where, "a whole number");
  if (!v.is_number_integer())
    throw InputError(where, key, "a whole number", v.dump().substr(0, 80));
  return v.get<std::int64_t>();
}

const ojson& object_at(const ojson& j, const char* key, const std::string& where) {
  const ojson& v = key_of(j, key, where, "an object");
  if (!v.is_object()) throw InputError(where, key, "an object", v.dump().substr(0, 80));
  return v;
}

const ojson& list_at(const ojson& j, const char* key, const std::string& where) {
  const ojson& v = key_of(j, key, where, "a list");
  if (!v.is_array()) throw InputError(where, key, "a list", v.dump().substr(0, 80));
  return v;
}

ojson parse_line(std::string_view line, const std::string& where, const char* what) {
  ojson j = ojson::parse(line, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw InputError(where, "", what, "a corrupt line");
  return j;
}

}  // namespace

LoggedTrial LoggedTrial::of(const TrialOutcome& t) {
  return {.value = t.value, .robot_seconds = t.robot_seconds, .detail = ojson(t.detail)};
}

void LoggedTrial::write_into(ojson& j) const {
  j["value"] = value;
  j["robot_seconds"] = robot_seconds;
  j["detail"] = detail;
}

LoggedTrial LoggedTrial::read(const ojson& j, const std::string& where) {
  if (!j.is_object()) throw InputError(where, "", "a trial object", j.dump().substr(0, 80));
  LoggedTrial t;
  t.value = number_at(j, "value", where);
  t.robot_seconds = number_at(j, "robot_seconds", where);
  if (const auto d = j.find("detail"); d != j.end()) t.detail = *d;
  return t;
}

ojson IterationRecord::to_json() const {
  ojson r = {{"iteration", iteration},
             {"learner", learner},
             {"base", base},
             {"increments", increments},
             {"bounds", bounds}};
  for (const auto& [k, v] : settings.items()) r[k] = v;
  ojson list = ojson::array();
  for (const LoggedPolicy& p : policies) {
    ojson entry = {{"values", p.values}};
    for (const auto& [k, v] : p.annotations.items()) entry[k] = v;
    entry["score"] = p.score;
    ojson trials = ojson::array();
    for (const LoggedTrial& t : p.trials) {
      ojson o = ojson::object();
      t.write_into(o);
      trials.push_back(std::move(o));
    }
    entry["trials"] = std::move(trials);
    list.push_back(std::move(entry));
  }
  r["policies"] = std::move(list);
  r["next_base"] = next_base;
  return r;
}

IterationRecord IterationRecord::parse(std::string_view line, const std::string& where) {
  return from_json(parse_line(line, where, "an iteration record (docs/run-directory.md)"), where);
}

IterationRecord IterationRecord::from_json(const ojson& j, const std::string& where) {
  IterationRecord r;
  r.iteration = whole_number_at(j, "iteration", where);
  if (const auto l = j.find("learner"); l != j.end() && l->is_string()) r.learner = *l;
  r.base = object_at(j, "base", where);
  if (const auto i = j.find("increments"); i != j.end()) r.increments = *i;
  if (const auto b = j.find("bounds"); b != j.end()) r.bounds = *b;
  for (const auto& [k, v] : j.items()) {
    if (k != "iteration" && k != "learner" && k != "base" && k != "increments" && k != "bounds" &&
        k != "policies" && k != "next_base")
      r.settings[k] = v;
  }
  const ojson& policies = list_at(j, "policies", where);
  for (std::size_t p = 0; p < policies.size(); ++p) {
    const std::string at = where + " policies[" + std::to_string(p) + "]";
    const ojson& entry = policies[p];
    if (!entry.is_object()) throw InputError(at, "", "a policy object", entry.dump().substr(0, 80));
    LoggedPolicy policy;
    policy.values = object_at(entry, "values", at);
    for (const auto& [k, v] : entry.items()) {
      if (k != "values" && k != "score" && k != "trials") policy.annotations[k] = v;
    }
    policy.score = number_at(entry, "score", at);
    const ojson& trials = list_at(entry, "trials", at);
    for (std::size_t t = 0; t < trials.size(); ++t) {
      policy.trials.push_back(
          LoggedTrial::read(trials[t], at + " trials[" + std::to_string(t) + "]"));
    }
    r.policies.push_back(std::move(policy));
  }
  r.next_base = object_at(j, "next_base", where);
  return r;
}

std::int64_t IterationRecord::trials() const {
  std::int64_t n = 0;
  for (const LoggedPolicy& p : policies) n += static_cast<std::int64_t>(p.trials.size());
  return n;
}

void IterationRecord::add_robot_seconds(double& total) const {
  for (const LoggedPolicy& p : policies) {
    double seconds = 0;
    for (const LoggedTrial& t : p.trials) seconds += t.robot_seconds;
    total += seconds;
  }
}

const LoggedPolicy* IterationRecord::base_policy() const {
  for (const LoggedPolicy& p : policies) {
    // Compared as sets of named values, whatever order a log wrote them in.
    if (nlohmann::json(p.values) == nlohmann::json(base)) return &p;
  }
  return nullptr;
}

ojson TrialRecord::to_json() const {
  ojson j = {{"iteration", iteration ? ojson(*iteration) : ojson("final")},
             {"policy", policy},
             {"trial", trial}};
  outcome.write_into(j);
  return j;
}

TrialRecord TrialRecord::parse(std::string_view line, const std::string& where) {
  return from_json(parse_line(line, where, "a trial record (docs/run-directory.md)"), where);
}

TrialRecord TrialRecord::from_json(const ojson& j, const std::string& where) {
  TrialRecord r;
  const ojson& it = key_of(j, "iteration", where, "an iteration number or \"final\"");
  if (it.is_number_integer()) {
    r.iteration = it.get<std::int64_t>();
  } else if (it != "final") {
    throw InputError(where, "iteration", "an iteration number or \"final\"",
                     it.dump().substr(0, 80));
  }
  r.policy = whole_number_at(j, "policy", where);
  r.trial = whole_number_at(j, "trial", where);
  r.outcome = LoggedTrial::read(j, where);
  return r;
}

template <class Record>
std::vector<Record> read_log_records(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "", "a readable log", "no such file or no permission");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<Record> records;
  for_each_jsonl_object<ojson>(
      text, file.string(), "a record of docs/run-directory.md", [&](ojson&& j, std::int64_t n) {
        records.push_back(Record::from_json(j, file.string() + ":" + std::to_string(n)));
      });
  return records;
}

template std::vector<IterationRecord> read_log_records(const std::filesystem::path&);
template std::vector<TrialRecord> read_log_records(const std::filesystem::path&);

}  // namespace laylearn
