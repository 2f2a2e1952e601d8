#include "layered/manifest.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/excerpt.hpp"
#include "core/format.hpp"

namespace laylearn {

std::string layer_dir(const std::string& layer) { return "layers/" + layer; }
std::string layer_result(const std::string& layer) { return layer_dir(layer) + "/result.yaml"; }
std::string layer_part(const std::string& layer, const std::string& part_layer) {
  return layer_dir(layer) + "/parts/" + part_layer + ".yaml";
}
std::string ManifestLayer::dir() const { return layer_dir(name); }
std::string ManifestLayer::result() const { return layer_result(name); }
std::string ManifestLayer::part(const std::string& layer) const { return layer_part(name, layer); }
namespace {

using ojson = nlohmann::ordered_json;
constexpr const char* kFormat = "laylearn stack manifest 1";

LayerStatus status_from(const std::string& s, const std::string& file) {
  for (LayerStatus v : {LayerStatus::pending, LayerStatus::running, LayerStatus::finished,
                        LayerStatus::stale}) {
    if (to_string(v) == s) return v;
  }
  throw InputError(file, "layers[].status", "pending, running, finished or stale", quote_input(s));
}

}  // namespace

std::string to_string(LayerStatus s) {
  switch (s) {
    case LayerStatus::pending:
      return "pending";
    case LayerStatus::running:
      return "running";
    case LayerStatus::finished:
      return "finished";
    case LayerStatus::stale:
      return "stale";
  }
  return "?";
}

ManifestLayer* Manifest::find(const std::string& name) {
  for (ManifestLayer& l : layers) {
    if (l.name == name) return &l;
  }
  return nullptr;
}

void write_manifest(const std::filesystem::path& file, const Manifest& m) {
  ojson layers = ojson::array();
  for (const ManifestLayer& l : m.layers) {
    ojson uses = ojson::array();
    for (const LayerUse& u : l.uses) uses.push_back({{"layer", u.layer}, {"as", u.setting}});
    ojson layer = {{"name", l.name},
                   {"task", l.task},
                   {"learner", l.learner},
                   {"uses", uses},
                   {"status", to_string(l.status)},
                   {"dir", l.dir()},
                   {"result", l.result()},
                   {"result_sha256", l.result_sha256 ? ojson(*l.result_sha256) : ojson()}};
    if (l.config_sha256) {  // the inputs are recorded with the config they were made from
      layer["config_sha256"] = *l.config_sha256;
      ojson inputs = ojson::array();
      for (const auto& [lower, hash] : l.inputs) {
        inputs.push_back({{"layer", lower}, {"result_sha256", hash}});
      }
      layer["inputs"] = inputs;
    }
    if (!l.parts.empty()) {
      ojson parts = ojson::array();
      for (const ManifestPart& p : l.parts) {
        parts.push_back({{"layer", p.layer},
                         {"result", l.part(p.layer)},
                         {"result_sha256", p.result_sha256 ? ojson(*p.result_sha256) : ojson()}});
      }
      layer["parts"] = parts;
    }
    layers.push_back(layer);
  }
  const ojson j = {{"format", kFormat}, {"experiment", "experiment.yaml"}, {"layers", layers}};
  write_file_atomically(file, j.dump(2) + "\n");
}

Manifest read_manifest(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw InputError(file.string(), "", "a readable manifest", "no such file or no permission");
  }
  std::ostringstream text;
  text << in.rdbuf();
  const auto j = nlohmann::json::parse(text.str(), nullptr, false);
  const std::string f = file.string();
  if (j.is_discarded() || !j.is_object())
    throw InputError(f, "", "a JSON object", "something else");
  if (j.value("format", "") != kFormat) throw InputError(f, "format", kFormat, "something else");
  Manifest m;
  try {
    for (const auto& l : j.at("layers")) {
      ManifestLayer ml;
      ml.name = l.at("name").get<std::string>();
      // The name is a folder's: DIR/layers/<name>.
      if (!is_plain_folder_name(ml.name))
        throw InputError(f, "layers[].name", kFolderNameRule, quote_input(ml.name));
      ml.task = l.at("task").get<std::string>();
      ml.learner = l.at("learner").get<std::string>();
      for (const auto& u : l.at("uses")) {
        ml.uses.push_back({u.at("layer").get<std::string>(), u.at("as").get<std::string>()});
        if (!is_plain_folder_name(ml.uses.back().layer))
          throw InputError(f, "layers[].uses[].layer", kFolderNameRule,
                           quote_input(ml.uses.back().layer));
      }
      ml.status = status_from(l.at("status").get<std::string>(), f);
      if (!l.at("result_sha256").is_null())
        ml.result_sha256 = l.at("result_sha256").get<std::string>();
      if (l.contains("config_sha256")) {
        ml.config_sha256 = l.at("config_sha256").get<std::string>();
        for (const auto& input : l.at("inputs")) {
          ml.inputs.emplace_back(input.at("layer").get<std::string>(),
                                 input.at("result_sha256").get<std::string>());
        }
      }
      if (l.contains("parts")) {
        for (const auto& p : l.at("parts")) {
          ManifestPart part{p.at("layer").get<std::string>(), std::nullopt};
          if (!is_plain_folder_name(part.layer))
            throw InputError(f, "layers[].parts[].layer", kFolderNameRule, quote_input(part.layer));
          if (!p.at("result_sha256").is_null())
            part.result_sha256 = p.at("result_sha256").get<std::string>();
          ml.parts.push_back(std::move(part));
        }
      }
      m.layers.push_back(std::move(ml));
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(f, "layers", "the layers of a stack manifest",
                     "a bad entry: " + json_error_text(e.what()));
  }
  return m;
}

}  // namespace laylearn
