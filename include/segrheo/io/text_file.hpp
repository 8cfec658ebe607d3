// Whole files as text, and the cells of a CSV line: the small readers every part of the I/O
// needs once.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace segrheo {

// The bytes of `path` as they are; std::runtime_error "cannot read PATH" when it cannot be read.
std::string read_text_file(const std::filesystem::path& path);

// A case file's text, for the loaders: a regular file only (a device or a pipe would never end);
// ConfigError "cannot open the case file" / "cannot read the case file" naming `path`.
std::string read_case_file(const std::string& path);

// Writes `text` to `path` whole: into PATH.tmp, renamed to PATH once complete, so that a reader
// never sees half a file; std::runtime_error "cannot write PATH".
void write_text_file(const std::filesystem::path& path, const std::string& text);

// The comma-separated cells of `line`, each trimmed of blanks (and a trailing CR).
std::vector<std::string> split_csv_line(const std::string& line);

}  // namespace segrheo
