// libFuzzer target for the case-file loader and validator (segrheo::load_case_text).
//
// The contract under test: whatever the bytes, load_case_text either returns a valid case or
// throws segrheo::ConfigError with at least one located, non-empty message. Never a crash, an
// abort, a hang, a leak, a sanitizer report or any other exception. Only ConfigError is caught
// here: anything else propagates out of LLVMFuzzerTestOneInput and libFuzzer reports it.
//
// A case that loads must meet every rule of validate_case, and survive a round trip:
// resolved_case_yaml() of it loads again, and resolving that reproduces the same text (the
// resolved form is a fixed point).
//
// Built two ways (see fuzz/CMakeLists.txt): linked with -fsanitize=fuzzer as the fuzzer, or with
// replay_main.cpp as a plain program that runs saved inputs (the regression test).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "segrheo/errors.hpp"
#include "segrheo/io/case_loader.hpp"
#include "segrheo/model/case_validation.hpp"

namespace {

constexpr const char* kSource = "fuzz-input.yaml";

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "case_loader_fuzzer: %s\n%s\n", what, detail.c_str());
  std::abort();
}

void check_error(const segrheo::ConfigError& e) {
  if (e.issues().empty()) fail("ConfigError without any issue", e.what());
  for (const auto& issue : e.issues()) {
    if (issue.message.empty()) fail("ConfigError issue with an empty message", e.what());
    if (issue.file != kSource) fail("ConfigError issue does not name the source", e.what());
    if (issue.line < 0) fail("ConfigError issue with a negative line", e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  segrheo::LoadedCase loaded;
  try {
    loaded = segrheo::load_case_text(text, kSource);
  } catch (const segrheo::ConfigError& e) {
    check_error(e);
    return 0;  // a clear error: the expected outcome for almost every input
  }

  // A case the loader accepts meets every rule of validate_case (the loader reports them all).
  const segrheo::CaseValidation rules = segrheo::validate_case(loaded.value);
  if (!rules.ok()) {
    fail("a loaded case breaks a rule of validate_case",
         rules.errors.front().key + ": " + rules.errors.front().message);
  }

  // A valid case: its resolved form must load again and resolve to the same text.
  const std::string resolved = segrheo::resolved_case_yaml(loaded.value);
  segrheo::LoadedCase again;
  try {
    again = segrheo::load_case_text(resolved, kSource);
  } catch (const segrheo::ConfigError& e) {
    fail("resolved_case_yaml() of a valid case does not load again",
         std::string(e.what()) + "\n--- resolved YAML ---\n" + resolved);
  }
  const std::string resolved_again = segrheo::resolved_case_yaml(again.value);
  if (resolved_again != resolved) {
    fail("resolved_case_yaml() is not a fixed point",
         "--- first ---\n" + resolved + "--- second ---\n" + resolved_again);
  }
  return 0;
}
