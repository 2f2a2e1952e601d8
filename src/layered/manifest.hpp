// DIR/manifest.json of a stack run (docs/layered-learning.md): the layers in training order, what
// each has got to, and a SHA-256 of every frozen result. Written atomically at every change.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "layered/layer.hpp"

namespace laylearn {

// stale: the layer's result was made from a config or lower results that have since changed; it
// is being moved aside to be re-learned (docs/layered-learning.md, "Stale layers").
enum class LayerStatus { pending, running, finished, stale };
std::string to_string(LayerStatus s);

// A frozen part of a layer that re-opened lower parameters: its own parameters, or a lower
// layer's result refined by it (`layer` names which).
struct ManifestPart {
  std::string layer;
  std::optional<std::string> result_sha256;  // set once the layer is finished
};

struct ManifestLayer {
  std::string name;
  std::string task;
  std::string learner;
  std::vector<LayerUse> uses;
  LayerStatus status = LayerStatus::pending;
  std::optional<std::string> result_sha256;  // set once finished
  std::vector<ManifestPart> parts;            // empty unless the layer re-opens lower parameters
  // What the finished result was made from: the SHA-256 of the layer's entry in experiment.yaml
  // and of each used lower layer's result. Unset in manifests written before they were recorded.
  std::optional<std::string> config_sha256;
  std::vector<std::pair<std::string, std::string>> inputs;  // {lower layer, its result's SHA-256}
  // Paths relative to the stack directory (the free functions below).
  std::string dir() const;
  std::string result() const;
  std::string part(const std::string& layer) const;
};

// A layer's files, relative to the stack directory: its run directory, its frozen result, and
// the part of it that belongs to `part_layer` (a layer that re-opens lower parameters).
std::string layer_dir(const std::string& layer);
std::string layer_result(const std::string& layer);
std::string layer_part(const std::string& layer, const std::string& part_layer);

struct Manifest {
  std::vector<ManifestLayer> layers;
  ManifestLayer* find(const std::string& name);
};

void write_manifest(const std::filesystem::path& file, const Manifest& m);
// A missing, unreadable or malformed manifest is an InputError naming the file and key.
Manifest read_manifest(const std::filesystem::path& file);

}  // namespace laylearn
