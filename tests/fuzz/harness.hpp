// What every fuzz harness shares: the libFuzzer entry point it defines, and the rule that decides
// what is a finding. A reader may refuse any input with a UserError (that is its job); any other
// exception escaping it is a finding, reported with its type before the process aborts, so that
// libFuzzer (or the replay driver) records the input. Crashes, sanitizer reports, timeouts and
// memory over the limit are findings by themselves.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>

#include "frontend/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace safemotion::fuzz {

/// Where the readers look for the files an input names (model.urdf): the source tree.
inline std::string source_dir() { return SAFEMOTION_SOURCE_DIR; }

/// Runs READ; a UserError is the expected refusal, anything else aborts with its description.
template <typename Read>
void expect_only_user_errors(const char* harness, Read&& read) {
  try {
    read();
  } catch (const UserError& e) {
    // SAFEMOTION_FUZZ_VERBOSE=1: say why, to see how far a seed gets (a seed refused early
    // fuzzes little more than the parser).
    static const bool verbose = std::getenv("SAFEMOTION_FUZZ_VERBOSE") != nullptr;
    if (verbose) std::fprintf(stderr, "%s: user error: %s\n", harness, e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: finding: %s escaped the reader: %s\n", harness, typeid(e).name(),
                 e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "%s: finding: a non-standard exception escaped the reader\n", harness);
    std::abort();
  }
}

/// A property every input must have (a round trip, an invariant): its failure is a finding.
inline void require(bool holds, const char* harness, const std::string& what) {
  if (holds) return;
  std::fprintf(stderr, "%s: finding: %s\n", harness, what.c_str());
  std::abort();
}

/// Bytes taken from the front of an input to choose what the harness does with the rest (which
/// root and tip, which locks): a byte past the end reads as 0, so every input is usable.
class Choices {
 public:
  Choices(const std::uint8_t* data, std::size_t size, std::size_t count)
      : data_(data), count_(count < size ? count : size) {}
  std::uint8_t byte(std::size_t i) const { return i < count_ ? data_[i] : 0; }
  /// The bytes after the choices.
  std::string rest(const std::uint8_t* data, std::size_t size) const {
    return std::string(reinterpret_cast<const char*>(data) + count_, size - count_);
  }

 private:
  const std::uint8_t* data_;
  std::size_t count_;
};

}  // namespace safemotion::fuzz
