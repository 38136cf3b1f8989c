// robodojo export RUN_DIR|CHECKPOINT --format json|onnx --out FILE
#include <iostream>

#include "app/app_catalog.h"
#include "app/cli/cli_support.h"
#include "app/cli/command.h"
#include "core/base/atomic_file.h"
#include "core/base/input_error.h"
#include "core/train/model_export.h"
#include "core/train/onnx_model_writer.h"
#include "core/train/policy_model.h"

namespace dojo::app {
namespace {

class ExportCommand final : public Command {
 public:
  CLI::App* declare(CLI::App& parent) override {
    CLI::App* sub = parent.add_subcommand("export", "Export a checkpoint's policy as a portable model file.");
    sub->add_option("target", m_target, "A run folder (its newest valid checkpoint) or a .ckpt file.")->required();
    sub->add_option("--format", m_format,
                    "Model format: json (architecture, weights, normalization, spaces) or onnx (the same as one ONNX "
                    "graph: obs → action).")
        ->default_val("json");
    sub->add_option("--out", m_out, "File to write (written atomically).")->required();
    return sub;
  }

  int run() override {
    // The format first, then the checkpoint, then one atomic write.
    if (m_format != "json" && m_format != "onnx")
      throw core::InputError({"", 0, 0, "--format"}, "unknown format '" + m_format + "' (known: json, onnx)");
    const core::RestoredRun run = core::restoreRun(appCatalog(), folderArgument(m_target));
    const core::PolicyModel model = core::policyModelOf(run);
    const std::string where = run.checkpointPath.string();
    const std::string text = m_format == "json" ? core::modelJson(model, where) : core::writeOnnxModel(model, where);
    try {
      core::writeFileAtomically(m_out, text);
    } catch (const std::runtime_error& e) {
      throw core::InputError({m_out, 0, 0, "--out"}, "cannot write the model file");
    }
    std::cout << "exported " << run.config.sceneId << " / " << run.config.algorithmId << " policy (step "
              << run.checkpoint.steps << ") to " << m_out << std::endl;
    return kExitOk;
  }

 private:
  std::string m_target, m_format = "json", m_out;
};

}  // namespace

std::unique_ptr<Command> makeExportCommand() { return std::make_unique<ExportCommand>(); }

}  // namespace dojo::app
