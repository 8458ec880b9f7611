#include "runtime/problem/yaml_documents.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <sstream>

namespace safemotion {
namespace {

/// Records where each document starts; the parser's other events are not needed.
class DocumentStartRecorder : public YAML::EventHandler {
 public:
  explicit DocumentStartRecorder(DocumentStarts& out) : out_(out) {}
  void OnDocumentStart(const YAML::Mark& mark) override {
    out_.stuck = !out_.marks.empty() && out_.marks.back().pos == mark.pos;
    out_.marks.push_back(mark);
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}

 private:
  DocumentStarts& out_;
};

}  // namespace

DocumentStarts document_starts(const std::string& text) {
  DocumentStarts starts;
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStartRecorder recorder(starts);
  while (!starts.stuck && parser.HandleNextDocument(recorder)) {
  }
  return starts;
}

}  // namespace safemotion
