# The compiler: expression graph, passes, emitters (a library, so tests can drive it) and safegen.
add_library(safemotion_codegen
  ir/graph.cpp
  ir/expr.cpp
  derive_dynamics.cpp
  passes/rebuild.cpp
  passes/fold_constants.cpp
  passes/simplify.cpp
  passes/eliminate_dead.cpp
  passes/flatten.cpp
  passes/pair_sincos.cpp
  pipeline.cpp
  interpreter.cpp
  sha256.cpp
  model_hash.cpp
  text_escape.cpp
  generate.cpp
  emit/kernel_source.cpp
  emit/header_emitter.cpp
  emit/double_emitter.cpp
  emit/derivative_emitter.cpp
  emit/interval_emitter.cpp
  emit/manifest_emitter.cpp
  chain_report.cpp
  cli_common.cpp
)
target_include_directories(safemotion_codegen PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(safemotion_codegen PUBLIC safemotion_frontend safemotion_interval nlohmann_json::nlohmann_json CLI11::CLI11)

add_executable(safegen safegen_main.cpp)
target_link_libraries(safegen PRIVATE safemotion_codegen)
