#pragma once

// Output paths that stay inside their folder. Every file rpd writes below a folder given by the
// user (a results root, a results folder, a knowledge base, an --out folder) is named by joining
// a name that came from a config, a data file or an argument onto that folder; JoinUnder makes
// the join refuse to leave the folder, lexically (an absolute name, a `..` component) or through
// a symbolic link that already exists below the folder. The folder itself may be a symbolic link
// (the user chose it). The check is made when the path is built, before anything is written; it
// guards against careless and hostile names, not against another process changing the folder
// concurrently.

#include <string>
#include <string_view>

namespace rpd::core {

/// Whether `name` is a plain name: 1 to 255 bytes of ASCII letters, digits, '_', '-' and '.',
/// not starting with '.' (so never "", ".", ".." or a hidden file, and never a path).
bool IsPlainName(std::string_view name);

/// The description of a plain name used in messages: "a plain name (letters, digits, _, - and .,
/// not starting with .)".
std::string_view PlainNameRule();

/// `root`/`relative`, after checking that it lies under `root`: `relative` must be non-empty and
/// relative, without `..` components, and the path must not resolve outside `root` through a
/// symbolic link (existing components are resolved; `root` itself is taken as it resolves).
/// `what` names the value in the message (e.g. "name", "--out", "metric"). Returns the joined
/// path, not resolved. Throws ConfigError "WHAT: 'RELATIVE' ... outside ROOT ..." on refusal and
/// IoError when the folder cannot be examined.
std::string JoinUnder(const std::string& root, const std::string& relative, std::string_view what);

}  // namespace rpd::core
