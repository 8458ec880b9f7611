// Results CSV (what a resumed `safeplan multistart` or `safeplan sweep` reads; the first line's
// format names which) -> records -> the summary it writes, and the settings check a resume
// makes. Every record read must write back as the line it reads as (results_row after
// parse_results_row is a fixed point), so a resume never changes a finished run.
#include <string>

#include "runtime/multistart/results_file.hpp"
#include "runtime/multistart/summary.hpp"
#include "tests/fuzz/harness.hpp"

namespace safemotion::fuzz {
namespace {

constexpr const char* kName = "fuzz_results_csv";

void exercise(const std::string& text) {
  const std::string source = "fuzz.csv";
  const std::string sweep_format = std::string("# ") + multistart::kSweepResults.format;
  const multistart::ResultsLayout& layout =
      text.rfind(sweep_format, 0) == 0 ? multistart::kSweepResults : multistart::kMultistartResults;
  const multistart::ResultsContent c = multistart::parse_results(text, source, layout);
  require(c.complete_bytes <= text.size(), kName, "complete_bytes past the end of the file");
  for (const multistart::RunRecord& r : c.records) {
    const std::string line = multistart::results_row(r, layout);
    const std::string again =
        multistart::results_row(multistart::parse_results_row(line, layout, source, 3), layout);
    require(again == line, kName, "a record that does not write back as read: " + line);
  }
  const multistart::Summary s = multistart::summarise(c.records, 1e-6);
  (void)multistart::summary_markdown(s, c.settings);
  (void)multistart::summary_json(s, c.settings, source).dump();
  const nlohmann::ordered_json wanted = {{"method", "safe"}, {"cost", "time"}, {"runs", 4}};
  expect_only_user_errors(kName, [&] { multistart::check_settings(c.settings, wanted, source); });
}

}  // namespace
}  // namespace safemotion::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace safemotion::fuzz;
  const std::string text(reinterpret_cast<const char*>(data), size);
  expect_only_user_errors(kName, [&] { exercise(text); });
  return 0;
}
