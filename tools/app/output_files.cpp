#include "tools/app/output_files.h"

#include "geometry/error.h"

#include <unistd.h>

#include <fstream>
#include <string>
#include <system_error>

namespace ramus::app {

OutputFiles::~OutputFiles() {
    for (const Staged& s : staged_) {
        std::error_code ec;
        std::filesystem::remove(s.temporary, ec);
    }
}

std::filesystem::path OutputFiles::stage(const std::filesystem::path& target) {
    const std::filesystem::path folder =
        target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec)) {
        throw geometry::IoError("cannot write '" + target.string() + "': the folder '" +
                                folder.string() + "' does not exist");
    }
    std::string name = ".";
    name += target.stem().string();
    name += ".ramus-";
    name += std::to_string(getpid());
    name += "-";
    name += std::to_string(staged_.size());
    name += target.extension().string();
    const std::filesystem::path temporary = folder / name;
    {
        std::ofstream probe(temporary, std::ios::binary);
        if (!probe) {
            throw geometry::IoError("cannot write '" + target.string() + "': the folder '" +
                                    folder.string() + "' is not writable");
        }
    }
    staged_.push_back({temporary, target});
    return temporary;
}

void OutputFiles::commit() {
    for (const Staged& s : staged_) {
        std::error_code ec;
        std::filesystem::rename(s.temporary, s.target, ec);
        if (ec) {
            throw geometry::IoError("cannot write '" + s.target.string() + "': " + ec.message());
        }
    }
    staged_.clear();
}

} // namespace ramus::app
