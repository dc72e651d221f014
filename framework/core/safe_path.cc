#include "framework/core/safe_path.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include <fmt/format.h>

#include "framework/core/error.h"

namespace rpd::core {

namespace fs = std::filesystem;

bool IsPlainName(std::string_view name) {
  if (name.empty() || name.size() > 255 || name.front() == '.') return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.';
  });
}

std::string_view PlainNameRule() {
  return "a plain name (letters, digits, _, - and ., not starting with .)";
}

namespace {

// whether `inner` is `outer` or lies below it (both normalized, absolute)
bool IsWithin(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
    if (o->empty()) continue;  // a trailing separator
    if (i == inner.end() || *i != *o) return false;
  }
  return true;
}

fs::path Resolved(const fs::path& path) {
  std::error_code ec;
  fs::path out = fs::weakly_canonical(path.empty() ? fs::path(".") : path, ec);
  if (ec) {
    throw IoError(fmt::format("{}: cannot resolve the path: {}", path.string(), ec.message()));
  }
  return out;
}

}  // namespace

std::string JoinUnder(const std::string& root, const std::string& relative, std::string_view what) {
  const std::string shown_root = root.empty() ? "." : root;
  const auto refuse = [&](std::string_view why) {
    throw ConfigError(fmt::format("{}: '{}' {}; refused, so that nothing is written outside {}",
                                  what, relative, why, shown_root));
  };
  if (relative.empty()) refuse("is empty");
  const fs::path rel(relative);
  if (rel.has_root_directory() || rel.has_root_name()) refuse("is an absolute path");
  for (const fs::path& part : rel) {
    if (part == "..") refuse("has a '..' component");
  }
  // follow the existing components one by one, resolving every symbolic link (dangling ones
  // too: a database opened through one would be created at its target)
  const fs::path resolved_root = Resolved(root);
  fs::path current = resolved_root;
  for (const fs::path& part : rel) {
    if (part.empty() || part == ".") continue;
    fs::path next = current / part;
    for (int hops = 0;; ++hops) {
      std::error_code ec;
      const fs::file_status status = fs::symlink_status(next, ec);
      if (ec || !fs::is_symlink(status)) break;
      if (hops == 40) refuse("leads through too many symbolic links");
      fs::path target = fs::read_symlink(next, ec);
      if (ec) {
        throw IoError(
            fmt::format("{}: cannot read the symbolic link: {}", next.string(), ec.message()));
      }
      if (target.is_relative()) target = next.parent_path() / target;
      next = Resolved(target.lexically_normal());
    }
    current = next.lexically_normal();
    if (!IsWithin(current, resolved_root)) {
      refuse(fmt::format("resolves to {} through a symbolic link", current.string()));
    }
  }
  return (root.empty() ? rel : fs::path(root) / rel).string();
}

}  // namespace rpd::core
