// What every reader of a user's file checks before it opens it: a regular file (a FIFO or a
// device would hang the run or never end) of at most the bytes its reader can hold (a file larger
// than that is refused before a byte is read, so the refusal costs no memory).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace hallway::config {

// Logs, dataset files, TUM and CSV files and sweep shards are read whole: at most 256 MiB (a
// CARMEN log holds about 5 bytes in memory per byte of file; the shared logs are 8 and 16 MB).
inline constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t(256) << 20;

// Empty when path is a regular file of at most max_bytes; otherwise the problem, starting with the
// path: "P: does not exist", "P: is a folder; expected WHAT", "P: is not a regular file (a pipe or
// a device); expected WHAT", "P: N bytes; WHAT may have at most M".
std::string input_file_problem(const std::filesystem::path& path, std::uintmax_t max_bytes, const std::string& what);

// The file's bytes, after input_file_problem and reading at most max_bytes whatever size the file
// reports (a /proc file reports 0 and may never end). Empty and `problem` set when it cannot.
std::string read_input_file(const std::filesystem::path& path, std::uintmax_t max_bytes, const std::string& what,
                            std::string& problem);

}  // namespace hallway::config
