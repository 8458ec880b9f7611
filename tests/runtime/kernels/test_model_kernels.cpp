// Matching kernels to a model (runtime/kernels/model_kernels.hpp, runtime/kernels/kernel_set.hpp):
// a shipped set carries the hash and the canonical text of its model, and is used only when both
// are the model's own; one whose hash matches but whose text differs is never used.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "codegen/model_hash.hpp"
#include "frontend/errors.hpp"
#include "runtime/kernels/model_kernels.hpp"

namespace safemotion {
namespace {

ModelReference hoap3(const std::string& plane) {
  ModelReference ref;
  ref.urdf = std::string(SAFEMOTION_SOURCE_DIR) + "/models/hoap3/hoap3.urdf";
  ref.root = "l_sole";
  ref.tip = "r_sole";
  ref.plane = plane;
  return ref;
}

TEST(ModelKernels, ShippedSetsCarryTheCanonicalTextOfTheirModel) {
  set_kernel_provider(nullptr);
  for (const char* plane : {"none", "sagittal"}) {
    const ModelWithKernels mk =
        load_model_with_kernels(hoap3(plane), ".", "test", shipped_kernels());
    ASSERT_NE(mk.kernels, nullptr) << plane;
    const std::string text = codegen::canonical_model_text(mk.model);
    EXPECT_EQ(mk.kernels->model_text, text) << mk.kernels->name;
    EXPECT_EQ(mk.kernels->model_hash, codegen::hash_text(text)) << mk.kernels->name;
  }
}

TEST(ModelKernels, ASetWhoseHashMatchesButWhoseTextDiffersIsNotUsed) {
  set_kernel_provider(nullptr);
  const ModelWithKernels mk =
      load_model_with_kernels(hoap3("none"), ".", "test", shipped_kernels());
  ASSERT_NE(mk.kernels, nullptr);
  const std::string text = codegen::canonical_model_text(mk.model);
  const std::string hash = codegen::hash_text(text);

  // What a collision would look like: another model's kernels under this model's hash (here the
  // same kernels with one body's mass changed in the text they claim).
  KernelSet forged = *mk.kernels;
  const size_t body = forged.model_text.find("\nbody ");
  ASSERT_NE(body, std::string::npos) << forged.model_text;
  forged.model_text.insert(body + 6, "0x1p+0 ");
  ASSERT_EQ(forged.model_hash, hash);
  const std::vector<KernelSet> available = {forged};
  EXPECT_EQ(find_kernels(available, hash, text), nullptr);
  EXPECT_EQ(find_kernels({*mk.kernels}, hash, text)->name, mk.kernels->name);

  try {
    load_model_with_kernels(hoap3("none"), ".", "forged.json", available);
    ADD_FAILURE() << "the forged kernel set was accepted";
  } catch (const UserError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("forged.json"), std::string::npos) << message;
    EXPECT_NE(message.find(hash), std::string::npos) << message;
    EXPECT_NE(message.find("another canonical text"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace safemotion
