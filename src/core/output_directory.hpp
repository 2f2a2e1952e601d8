// The one rule for the directory a command writes into (--out) and the one it continues
// (--resume): learning runs (runs/run_directory), stacks (layered/stack) and comparisons
// (compare/comparison) all check theirs here, so the three say the same thing the same way.
#pragma once

#include <filesystem>
#include <initializer_list>
#include <string_view>

namespace laylearn {

// A directory to start afresh in (--out): new, and then its nearest existing ancestor must be a
// directory so that it can be made; or an empty directory. `kind` names what the command keeps
// there ("run", "stack run", "comparison"), `markers` the files that show one is already there,
// in which case the error says to add --resume. Throws InputError keyed "--out".
void check_new_output_directory(const std::filesystem::path& dir, std::string_view kind,
                                std::initializer_list<std::filesystem::path> markers);

// A directory to continue (--resume): it exists and holds `marker`, the file a started `kind`
// always has (a run's config.yaml, a stack's experiment.yaml, a comparison's plan). Throws
// InputError keyed "--resume". What must also match (config, logs) is the caller's to check.
void check_resume_directory(const std::filesystem::path& dir, std::string_view kind,
                            const std::filesystem::path& marker);

}  // namespace laylearn
