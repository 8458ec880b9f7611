#include "runtime/kernels/jit/jit_kernels.hpp"

#include <array>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <future>
#include <utility>

#include "codegen/model_hash.hpp"
#include "frontend/errors.hpp"
#include "runtime/kernels/jit/kernel_cache.hpp"
#include "runtime/kernels/model_kernels.hpp"

namespace safemotion::jit {
namespace {

namespace fs = std::filesystem;

std::atomic<int> compiles{0}, cache_hits{0}, recoveries{0};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

/// The backends to try, in order.
std::vector<std::unique_ptr<CompilerBackend>> backends(const JitOptions& o) {
  std::vector<std::unique_ptr<CompilerBackend>> list;
  if (o.compiler.empty() || o.compiler == "clang") {
    if (auto clang = make_clang_backend())
      list.push_back(std::move(clang));
    else if (o.compiler == "clang")
      throw UserError(describe("environment", "SAFEMOTION_JIT_COMPILER",
                               "a compiler this build has", "clang",
                               "safemotion was configured without the Clang/LLVM 14 libraries"));
  }
  if (o.compiler.empty() || o.compiler == "system") list.push_back(make_system_backend());
  if (list.empty())
    throw UserError(
        describe("environment", "SAFEMOTION_JIT_COMPILER", "clang, system or unset", o.compiler));
  return list;
}

const char* part_name(Part part) { return part == Part::taylor ? "taylor" : "kernels"; }

bool timing_requested() { return env("SAFEMOTION_JIT_TIMING") == "1"; }

void print_report(const char* what, const PartReport& r) {
  if (r.from_cache)
    std::fprintf(stderr, "safeplan: jit: %s loaded from cache in %.3f s (%s backend, %s)\n", what,
                 r.load_seconds, r.backend.c_str(), r.cache_file.c_str());
  else
    std::fprintf(stderr,
                 "safeplan: jit: %s compiled in %.3f s, loaded in %.3f s (%s backend%s%s)\n", what,
                 r.compile_seconds, r.load_seconds, r.backend.c_str(),
                 r.cache_file.empty() ? ", not cached" : ", cached in ", r.cache_file.c_str());
}

/// Everything the compiled code depends on: the generator, the compiler and its flags, the
/// part's sources (which carry the model hash) and the runtime headers they include.
std::string cache_key(const KernelSources& s, Part part, CompilerBackend& backend,
                      const std::vector<std::string>& flags) {
  std::string text = std::string(codegen::kGeneratorVersion) + "\n" + backend.version() + "\n";
  for (const std::string& f : flags) text += f + "\n";
  std::vector<std::string> files = part_files(s, part);
  files.push_back(s.name + ".h");
  for (const codegen::GeneratedFile& g : s.files)
    for (const std::string& f : files)
      if (g.name == f) text += g.name + "\n" + g.text;
  text += s.runtime_headers;
  return s.model_hash + "-" + part_name(part) + "-" + backend.name() + "-" +
         codegen::hash_text(text);
}

/// The symbols of PART, or a reason they are unusable.
std::string check_symbols(const KernelSources& s, Part part, LoadedCode& code) {
  for (const std::string& name : part_symbols(s, part))
    if (!code.symbol(name)) return "it lacks " + name;
  if (part == Part::values_jacobian_interval) {
    auto hash = reinterpret_cast<const char* (*)()>(code.symbol(s.name + "_model_hash"));
    if (std::strcmp(hash(), s.model_hash.c_str()) != 0)
      return std::string("it was built for model ") + hash();
    // The hash alone could be forged: the code must carry this model's own canonical text.
    auto text = reinterpret_cast<const char* (*)()>(code.symbol(s.name + "_model_text"));
    if (text() != s.model_text) return "it was built for a model with another canonical text";
  }
  return "";
}

struct Obtained {
  std::unique_ptr<LoadedCode> code;
  PartReport report;
};

/// From the cache when it holds a usable entry, else compiled (and cached); each backend in
/// turn until one works.
Obtained obtain(const KernelSources& s, Part part, const JitOptions& o, const std::string& source) {
  const std::string dir = o.cache_dir.empty()  ? cache_directory()
                          : o.cache_dir == "-" ? ""
                                               : o.cache_dir;
  const std::vector<std::string> flags = compile_flags(s.include_dir);
  std::string failures;
  for (const std::unique_ptr<CompilerBackend>& backend : backends(o)) {
    Obtained r;
    r.report.backend = backend->name();
    try {
      const std::string key = cache_key(s, part, *backend, flags);
      WorkDir work;
      if (!dir.empty()) {
        r.report.cache_file = (fs::path(dir) / (key + ".kernels")).string();
        const auto start = std::chrono::steady_clock::now();
        CacheEntry entry = read_cache_entry(r.report.cache_file, key);
        std::string problem = entry.problem;
        if (entry.status == CacheEntry::valid) {
          try {
            r.code = backend->load(entry.blobs, work.path());
            problem = check_symbols(s, part, *r.code);
          } catch (const BackendError& e) {
            problem = e.what();
          }
          if (problem.empty()) {
            r.report.from_cache = true;
            r.report.load_seconds = seconds_since(start);
            ++cache_hits;
            return r;
          }
          r.code.reset();
        }
        if (entry.status != CacheEntry::missing) {
          std::fprintf(stderr, "safeplan: note: cache entry %s is unusable (%s); regenerating\n",
                       r.report.cache_file.c_str(), problem.c_str());
          std::error_code ec;
          fs::remove(r.report.cache_file, ec);
          r.report.recovered = true;
          ++recoveries;
        }
      }
      std::fprintf(stderr, "safeplan: note: compiling the %s of model %s just in time (%s)\n",
                   part == Part::taylor ? "Taylor kernels" : "kernels", s.model_hash.c_str(),
                   backend->name().c_str());
      const auto start = std::chrono::steady_clock::now();
      codegen::write_files(work.path(), s.files);
      const std::vector<std::string> blobs =
          backend->compile(part_files(s, part), flags, work.path());
      r.report.compile_seconds = seconds_since(start);
      ++compiles;
      const auto load_start = std::chrono::steady_clock::now();
      r.code = backend->load(blobs, work.path());
      if (const std::string problem = check_symbols(s, part, *r.code); !problem.empty())
        throw BackendError("the compiled code is unusable: " + problem);
      r.report.load_seconds = seconds_since(load_start);
      if (!r.report.cache_file.empty())
        if (const std::string why = write_cache_entry(r.report.cache_file, key, blobs);
            !why.empty()) {
          std::fprintf(stderr, "safeplan: note: cannot cache kernels in %s (%s)\n",
                       r.report.cache_file.c_str(), why.c_str());
          r.report.cache_file.clear();
        }
      return r;
    } catch (const BackendError& e) {
      failures += "\n  " + backend->name() + ": " + e.what();
    }
  }
  throw UserError(
      describe(source, "model", "kernels compiled just in time (no shipped kernel set matches)",
               "model hash " + s.model_hash + ": no compiler could build them:" + failures,
               "install clang-14 and libclang-cpp14-dev, or a C++ compiler (c++)"));
}

// The Taylor kernels load on first use, but KernelSet holds plain function pointers: each live
// JitKernels with lazy Taylor kernels owns one slot of trampolines that forward to it.
constexpr int kLazySlots = 16;
std::array<std::atomic<JitKernels*>, kLazySlots> lazy_owners{};

template <int Slot, int Order>
void lazy_taylor(const Interval* in, Interval* out) {
  lazy_owners[Slot].load()->taylor(Order)(in, out);
}

template <int Slot>
constexpr std::array<SetFn, kMaxTaylorOrder + 1> slot_trampolines() {
  static_assert(kMaxTaylorOrder == 4, "one trampoline per Taylor order");
  return {nullptr, lazy_taylor<Slot, 1>, lazy_taylor<Slot, 2>, lazy_taylor<Slot, 3>,
          lazy_taylor<Slot, 4>};
}

template <int... Slots>
constexpr std::array<std::array<SetFn, kMaxTaylorOrder + 1>, kLazySlots> all_trampolines(
    std::integer_sequence<int, Slots...>) {
  return {slot_trampolines<Slots>()...};
}

constexpr auto trampolines = all_trampolines(std::make_integer_sequence<int, kLazySlots>());

int claim_slot(JitKernels* owner) {
  for (int i = 0; i < kLazySlots; ++i) {
    JitKernels* none = nullptr;
    if (lazy_owners[i].compare_exchange_strong(none, owner)) return i;
  }
  return -1;
}

}  // namespace

JitOptions options_from_environment() {
  JitOptions o;
  o.cache_dir = env("SAFEMOTION_CACHE");
  o.compiler = env("SAFEMOTION_JIT_COMPILER");
  return o;
}

JitCounters jit_counters() { return {compiles.load(), cache_hits.load(), recoveries.load()}; }

JitKernels::JitKernels(const Model& model, const std::string& source, const JitOptions& options,
                       bool taylor_at_once)
    : source_(source), options_(options) {
  const auto start = std::chrono::steady_clock::now();
  sources_ = kernel_sources(model, source);
  generate_seconds_ = seconds_since(start);
  // Both parts at once keep both CPUs busy: the Jacobian unit alone takes longer than the
  // Taylor one since the series operations are calls (runtime/numeric/taylor.hpp).
  std::future<Obtained> taylor_part;
  if (taylor_at_once)
    taylor_part = std::async(std::launch::async,
                             [this] { return obtain(sources_, Part::taylor, options_, source_); });
  Obtained eager = obtain(sources_, Part::values_jacobian_interval, options_, source_);
  code_ = std::move(eager.code);
  report_ = eager.report;
  if (taylor_part.valid())
    std::call_once(taylor_once_, [&] {
      Obtained t = taylor_part.get();
      install_taylor(std::move(t.code), t.report);
    });

  KernelSet& k = kernels_;
  k.name = sources_.name;
  k.model_hash = sources_.model_hash;
  k.model_text = sources_.model_text;
  k.joints = sources_.joints;
  k.values = reinterpret_cast<ValuesFn>(code_->symbol(sources_.name + "_values"));
  k.jacobian = reinterpret_cast<JacobianFn>(code_->symbol(sources_.name + "_jacobian"));
  k.interval = reinterpret_cast<SetFn>(code_->symbol(sources_.name + "_interval"));
  k.layout = output_layout(k.joints, sources_.outputs);
  if (!taylor_code_) {
    slot_ = claim_slot(this);
    if (slot_ < 0) taylor(1);  // every slot taken: no laziness for this one
  }
  for (int order = 1; order <= kMaxTaylorOrder; ++order)
    k.taylor[order] = slot_ < 0 ? taylor_[order] : trampolines[slot_][order];
}

JitKernels::~JitKernels() {
  if (slot_ >= 0) lazy_owners[slot_].store(nullptr);
}

const PartReport* JitKernels::taylor_report() const {
  return taylor_code_ ? &taylor_report_ : nullptr;
}

SetFn JitKernels::taylor(int order) {
  std::call_once(taylor_once_, [this] { load_taylor(); });
  return taylor_[order];
}

void JitKernels::load_taylor() {
  Obtained t = obtain(sources_, Part::taylor, options_, source_);
  install_taylor(std::move(t.code), t.report);
}

void JitKernels::install_taylor(std::unique_ptr<LoadedCode> code, const PartReport& report) {
  for (int order = 1; order <= kMaxTaylorOrder; ++order)
    taylor_[order] =
        reinterpret_cast<SetFn>(code->symbol(sources_.name + "_taylor" + std::to_string(order)));
  taylor_report_ = report;
  taylor_code_ = std::move(code);
  if (timing_requested()) print_report("Taylor kernels", taylor_report_);
}

namespace {

KernelOrigin::Part origin_part(const char* name, const PartReport& r) {
  return {name, r.from_cache, r.compile_seconds, r.load_seconds};
}

ProvidedKernels provide_kernels(const Model& model, const std::string& source,
                                const KernelNeeds& needs) {
  static std::mutex mutex;
  // Never destroyed: the code must outlive every user of its entry points, including static
  // destructors; the pointer keeps it reachable, so leak checkers do not report it.
  static auto* built = new std::vector<std::unique_ptr<JitKernels>>;
  std::lock_guard<std::mutex> lock(mutex);
  const auto start = std::chrono::steady_clock::now();
  ProvidedKernels out;
  out.origin.linked = false;
  const std::string text = codegen::canonical_model_text(model);
  const std::string hash = codegen::hash_text(text);
  for (const auto& k : *built)
    if (k->kernels().model_hash == hash && k->kernels().model_text == text) {
      if (needs.taylor && !k->taylor_report()) {
        k->taylor(1);
        out.origin.parts.push_back(origin_part("taylor", *k->taylor_report()));
      }
      out.kernels = &k->kernels();
      out.origin.seconds = seconds_since(start);
      return out;
    }
  auto k = std::make_unique<JitKernels>(model, source, options_from_environment(), needs.taylor);
  out.origin.seconds = seconds_since(start);
  out.origin.parts.push_back(origin_part("kernels", k->report()));
  if (const PartReport* t = k->taylor_report())
    out.origin.parts.push_back(origin_part("taylor", *t));
  if (timing_requested()) {
    std::fprintf(stderr, "safeplan: jit: model %s: kernels generated in %.3f s\n", hash.c_str(),
                 k->generate_seconds());
    print_report("values, Jacobian and interval kernels", k->report());
    std::fprintf(stderr, "safeplan: jit: total %.3f s\n", out.origin.seconds);
  }
  built->push_back(std::move(k));
  out.kernels = &built->back()->kernels();
  return out;
}

}  // namespace

void install_jit_kernel_provider() { set_kernel_provider(&provide_kernels); }

}  // namespace safemotion::jit
