#pragma once
// How far a gaze run has got through each character's clip, for outputs made on other threads
// while it runs: glance-cli writes a clip's AMC and eye file as its frames are gazed, so that
// writing overlaps the gaze instead of following it.

#include <atomic>
#include <memory>
#include <vector>

namespace glance {

class GazeProgress {
 public:
  // `frames[c]`: the frame count of character c's clip.
  explicit GazeProgress(std::vector<int> frames);

  // Character c's frames [0, done) are final: their motion values and their track rows.
  void publish(int c, int done);
  // Blocks until character c's frames [0, frames) are final (at most its clip's).
  void wait_for(int c, int frames) const;
  // Blocks until every character's whole clip is final.
  void wait_all() const;

 private:
  std::vector<int> frames_;
  std::unique_ptr<std::atomic<int>[]> done_;
};

}  // namespace glance
