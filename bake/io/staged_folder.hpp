#pragma once
// Replacing an object's output folder as a whole or not at all. A bake writes into a staging folder
// beside the target; the parts of the old folder that this bake does not produce are hard-linked
// into it first (never written through: every writer renames a new file into place), so the
// staging folder is the complete new set. commit() flushes it and swaps it in with one
// renameat2(RENAME_EXCHANGE); the old set is then removed. Until then the old folder is untouched,
// and an exception or a signal (temporaries.hpp) removes the staging folder.
//
// Several processes may stage the same target (jobs of one plan write different products of one
// object, possibly on different machines sharing the folder): each holds an exclusive flock on
// `.<name>.lock` beside the target from construction to destruction, so they take turns and none
// carries over a set that another is about to replace. Under that lock a staging folder of the
// target is never anyone else's: the ones found are left by killed processes and removed.
#include <filesystem>
#include <string>
#include <vector>

namespace io {

class StagedFolder {
 public:
  // `replaced`: the top-level names in `target` that this bake writes anew (for example
  // {"texture", "model.gltf", "model.bin"}); everything else of the old folder is carried over.
  StagedFolder(std::filesystem::path target, std::vector<std::string> replaced);
  ~StagedFolder();  // removes the staging folder unless committed
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  // Where to write: `.<name>.staging-<pid>-<n>` beside the target.
  const std::filesystem::path& path() const { return staging_; }
  const std::filesystem::path& target() const { return target_; }

  // fsyncs every file and folder of the staging folder, swaps it with the target (or renames it
  // there when there is none yet), fsyncs the parent and removes the old set. Throws
  // std::runtime_error when a step fails; the target is then the old set or the new one, whole.
  void commit();

 private:
  std::filesystem::path target_, staging_;
  int lock_ = -1;  // the flock'ed file descriptor
  bool committed_ = false;
};

}  // namespace io
