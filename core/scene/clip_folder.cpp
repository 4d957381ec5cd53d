#include "core/scene/clip_folder.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <system_error>

namespace glance {

namespace {

namespace fs = std::filesystem;

bool is_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

// The .asf files of `folder`, by name (rule 3 wants the only one).
std::vector<std::string> asf_files_in(const fs::path& folder) {
  std::vector<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".asf" && is_file(it->path()))
      names.push_back(it->path().filename().string());
  return names;
}

// "a.asf, b.asf or c.asf"
std::string one_of(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return out;
}

// Rules 1 to 3 for `clip` (its folder's .asf files in `folder_asf`): sets asf or problem.
void find_skeleton(FolderClip& clip, const std::vector<std::string>& folder_asf) {
  const fs::path folder = fs::path(clip.amc).parent_path();
  std::vector<std::string> tried = {clip.base + ".asf"};
  for (const std::string& name : cmu_skeleton_names(clip.base)) tried.push_back(name);
  for (const std::string& name : tried)
    if (is_file(folder / name)) {
      clip.asf = (folder / name).string();
      return;
    }
  if (folder_asf.size() == 1) {
    clip.asf = (folder / folder_asf.front()).string();
    return;
  }
  clip.problem = "no skeleton: no " + one_of(tried) + " beside it, and its folder has " +
                 (folder_asf.empty()
                      ? std::string("no .asf file")
                      : std::to_string(folder_asf.size()) + " .asf files (which one is unclear)");
}

void find_environment(FolderClip& clip, const std::string& env_dir) {
  const std::string name = clip.base + ".environment";
  std::vector<fs::path> candidates = {fs::path(clip.amc).parent_path() / name};
  if (!env_dir.empty()) {
    candidates.push_back(fs::path(env_dir) / clip.relative_folder / name);
    if (!clip.relative_folder.empty()) candidates.push_back(fs::path(env_dir) / name);
  }
  for (const fs::path& p : candidates)
    if (is_file(p)) {
      clip.environment = p.string();
      return;
    }
}

}  // namespace

std::vector<std::string> cmu_skeleton_names(const std::string& base) {
  const std::size_t underscore = base.find('_');
  if (underscore == 0 || underscore == std::string::npos || underscore + 1 == base.size())
    return {};
  const std::string subject = base.substr(0, underscore);
  const std::size_t dash = base.find('-', underscore + 1);
  if (dash == underscore + 1) return {};  // no take
  std::vector<std::string> names;
  if (dash != std::string::npos && dash + 1 < base.size())
    names.push_back(subject + "-" + base.substr(dash + 1) + ".asf");
  names.push_back(subject + ".asf");
  return names;
}

Expected<std::vector<FolderClip>> find_folder_clips(const std::string& dir,
                                                    const ClipFolderOptions& options) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return Error{dir, 0, "not a folder"};
  fs::path root(dir);
  if (!root.has_filename() && root.has_relative_path()) root = root.parent_path();  // "a/" is "a"
  fs::recursive_directory_iterator it(root, fs::directory_options::skip_permission_denied, ec);
  if (ec) return Error{dir, 0, "cannot read the folder: " + ec.message()};
  std::vector<FolderClip> clips;
  for (const fs::recursive_directory_iterator end; it != end; it.increment(ec)) {
    if (ec) break;
    const fs::path& p = it->path();
    std::error_code e;
    if (it->is_directory(e)) {
      if (!options.skip.empty() && fs::equivalent(p, options.skip, e))
        it.disable_recursion_pending();
      continue;
    }
    if (p.extension() != ".amc" || !it->is_regular_file(e)) continue;
    FolderClip clip;
    clip.amc = p.string();
    clip.relative_folder = p.parent_path().lexically_relative(root).generic_string();
    if (clip.relative_folder == ".") clip.relative_folder.clear();
    clip.base = p.stem().string();
    clip.bytes = it->file_size(e);
    clips.push_back(std::move(clip));
  }
  if (ec) return Error{dir, 0, "cannot read the folder: " + ec.message()};
  std::sort(clips.begin(), clips.end(),
            [](const FolderClip& a, const FolderClip& b) { return a.amc < b.amc; });
  std::map<std::string, std::vector<std::string>> asf_of_folder;
  for (FolderClip& clip : clips) {
    const std::string folder = fs::path(clip.amc).parent_path().string();
    auto found = asf_of_folder.find(folder);
    if (found == asf_of_folder.end())
      found = asf_of_folder.emplace(folder, asf_files_in(folder)).first;
    find_skeleton(clip, found->second);
    find_environment(clip, options.env_dir);
  }
  return clips;
}

}  // namespace glance
