// The text of `segrheo help TOPIC`: docs/case-format.md cut into topics at build time
// (cmake/write_help.cmake), and the dotted keys of the case format.
#pragma once

#include <string>
#include <vector>

struct HelpTopic {
  const char* name;     // what `segrheo help NAME` takes
  const char* heading;  // the section's heading
  const char* text;     // the section, Markdown as in the file
};

const std::vector<HelpTopic>& help_topics();
const std::vector<std::string>& case_keys();
