// custom-layer EXPERIMENT OUT_DIR: registers this program's task and learner with laylearn, then
// learns the experiment's stack of layers bottom-up into OUT_DIR (a new folder; the run directory
// of docs/run-directory.md, as `laylearn run` writes it) and prints each layer's learned policy
// and score.
#include <yaml-cpp/yaml.h>

#include <exception>
#include <iostream>

#include "core/errors.hpp"
#include "layered/stack.hpp"
#include "one_plus_one.hpp"
#include "throw_task.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: " << argv[0] << " EXPERIMENT.yaml OUT_DIR\n";
    return 2;
  }
  example::register_throw_task();
  example::register_one_plus_one();
  try {
    laylearn::StackRequest request;
    request.config = argv[1];
    request.out = argv[2];
    const laylearn::StackSummary stack = laylearn::run_stack(request, std::cerr);
    for (const laylearn::StackLayerSummary& layer : stack.layers) {
      const YAML::Node result = YAML::LoadFile(layer.result_file.string());
      std::cout << layer.name << ":";
      for (const auto& p : result["policy"]) {
        std::cout << " " << p.first.as<std::string>() << " = " << p.second.as<double>();
      }
      std::cout << "; score " << result["score"].as<double>() << " ("
                << result["score_unit"].as<std::string>() << ")\n";
    }
    return 0;
  } catch (const laylearn::InputError& e) {
    std::cerr << e.what() << "\n";
    return laylearn::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
