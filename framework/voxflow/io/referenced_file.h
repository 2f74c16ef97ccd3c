#pragma once
// The input policy for files that a file names: a MetaImage header's
// ElementDataFile, a Voreen .dat's ObjectFileName, a voxflow-raw
// description's "file" (and, in processors/mesh_source, a glTF's buffers and
// images). Such a header may come from anyone, like a workspace, and
// "ElementDataFile = /etc/passwd" or "../../home/me/.ssh/id_rsa" would read
// whatever the user may read as voxels and show it. So the named file must
// lie in the header's folder or below it, compared after resolving ".." and
// symbolic links as far as they exist; an absolute name or one that leads
// out is refused with a message naming the header, the key and the path.
//
// The CLI and the editor apply the same default. Setting the environment
// variable VOXFLOW_READ_OUTSIDE=1 allows such names (for data laid out
// with shared raw files in a sibling folder, on the user's own say-so).
#include <filesystem>
#include <string>

namespace voxflow::io {

// header's folder / name, checked as above. Throws std::runtime_error.
std::filesystem::path referencedFile(const std::filesystem::path& header, const std::string& name,
                                     const std::string& key);

// Whether VOXFLOW_READ_OUTSIDE allows names outside the header's folder.
bool readingOutsideAllowed();

}  // namespace voxflow::io
