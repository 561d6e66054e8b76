#pragma once
// `include: [path, ...]`: the files a scene includes, read before it so that its own
// entries win over theirs (and a later include over an earlier one).

#include <string>
#include <vector>

#include "load/input_file.hpp"
#include "load/load_params.hpp"

namespace quatray::loading {

struct IncludedFile {
  std::string path;  ///< resolved against the including file's folder
  std::string text;
  Preamble preamble;
  Diagnostics diag;  ///< messages about this file, at its own lines
};

/// Reads the files `refs` names (written in `including`, whose messages go to
/// `including_diag`) and, first, the files each of them includes: the order in which
/// their entries apply. `chain` holds the canonical paths being read, for cycles.
void read_included_files(const std::string& including, const std::vector<IncludeRef>& refs,
                         const ReadAccess& access, Diagnostics& including_diag,
                         std::vector<std::string>& chain, std::vector<IncludedFile>& out);

}  // namespace quatray::loading
