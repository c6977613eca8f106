#include "cli/Command.h"

namespace hew::cli {

// Registrars are defined in their command's file. Keep one line per command.
void registerSolveCommand(CLI::App& app, CommandContext& context);
void registerStudyHandEyeCommand(CLI::App& app, CommandContext& context);
void registerStudyRobotWorldCommand(CLI::App& app, CommandContext& context);
void registerStudyProjectionCommand(CLI::App& app, CommandContext& context);
void registerPoseCommand(CLI::App& app, CommandContext& context);
void registerStudyPoseCommand(CLI::App& app, CommandContext& context);
void registerIntrinsicsCommand(CLI::App& app, CommandContext& context);
void registerTargetPoseCommand(CLI::App& app, CommandContext& context);
void registerImportCommand(CLI::App& app, CommandContext& context);
void registerDetectCommand(CLI::App& app, CommandContext& context);
void registerCalibrateCommand(CLI::App& app, CommandContext& context);
void registerExportCommand(CLI::App& app, CommandContext& context);
void registerSimulateCommand(CLI::App& app, CommandContext& context);
void registerAcquireCommand(CLI::App& app, CommandContext& context);
void registerReportCommand(CLI::App& app, CommandContext& context);
void registerServoCommand(CLI::App& app, CommandContext& context);
void registerStudyServoCommand(CLI::App& app, CommandContext& context);
void registerSelfCalibrateCommand(CLI::App& app, CommandContext& context);
void registerStudySelfCalibCommand(CLI::App& app, CommandContext& context);

const std::vector<Registrar>& commandRegistrars() {
  static const std::vector<Registrar> registrars = {
      &registerImportCommand,          &registerDetectCommand,
      &registerCalibrateCommand,       &registerReportCommand,
      &registerIntrinsicsCommand,      &registerTargetPoseCommand,
      &registerExportCommand,          &registerSimulateCommand,
      &registerAcquireCommand,         &registerSolveCommand,
      &registerStudyHandEyeCommand,    &registerStudyRobotWorldCommand,
      &registerStudyProjectionCommand, &registerPoseCommand,
      &registerStudyPoseCommand,       &registerServoCommand,
      &registerStudyServoCommand,      &registerSelfCalibrateCommand,
      &registerStudySelfCalibCommand,
  };
  return registrars;
}

CLI::App* studyCommand(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands([](CLI::App* a) { return a->get_name() == "study"; }))
    return sub;
  CLI::App* study = app.add_subcommand("study", "Reproduce one of the thesis' studies (CSV out)");
  study->require_subcommand(1);
  return study;
}

}  // namespace hew::cli
