#pragma once
// The files one command writes, all or nothing (DESIGN.md: no half-written results). Each output
// is written to a temporary name in its target folder (same extension, so writers that pick the
// format by it still do) and renamed into place by commit(), after every output was written;
// when anything fails first, the destructor removes the temporaries and no output of this run is
// left behind (a file that was there before is untouched until commit replaces it).
#include <filesystem>
#include <vector>

namespace ramus::app {

class OutputFiles {
public:
    OutputFiles() = default;
    OutputFiles(const OutputFiles&) = delete;
    OutputFiles& operator=(const OutputFiles&) = delete;
    ~OutputFiles();

    /// Where to write `target` for now: "<dir>/.<stem>.ramus-<pid>-<n><ext>". Throws
    /// geometry::IoError when the target's folder does not exist or is not writable.
    std::filesystem::path stage(const std::filesystem::path& target);
    /// Renames every staged file onto its target (same folder: atomic per file).
    void commit();

private:
    struct Staged {
        std::filesystem::path temporary, target;
    };
    std::vector<Staged> staged_;
};

} // namespace ramus::app
