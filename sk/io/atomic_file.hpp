// Writing result files so that a reader never sees half a file and an existing result is never
// left half-overwritten: the content goes to "<path>.tmp" first and is then renamed over <path>.
#pragma once

#include <filesystem>
#include <string_view>

namespace sk::io {

// Throws sk::Error naming the file when it cannot be written or renamed.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace sk::io
