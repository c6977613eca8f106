// `handeye-workbench detect SESSION`: detect the target in every sample's image and save.
#include "cli/Command.h"
#include "session/AtomicFile.h"
#include "session/SessionJson.h"
#include "session/SessionPipeline.h"

#include <iostream>

namespace hew::cli {

namespace {

struct DetectArgs {
  std::string session;
  bool redetect = true;
  int threads = 0, subpix = 0;
  bool allowOutsideImages = false;
  double maxImageMpixels = 50;
};

class ConsoleProgress final : public ProgressSink {
 public:
  void report(double, const std::string&) override {}
};

int runDetect(const DetectArgs& a) {
  // Held from the load to the save: a second process working on this session gets "in use"
  // instead of one of the two results being silently lost.
  auto lock = session::FileLock::acquire(a.session);
  if (!lock) {
    std::cerr << "error: " << lock.status().message() << "\n";
    return 2;
  }
  auto s = session::loadSession(a.session);
  if (!s) {
    std::cerr << "error: " << s.status().message() << "\n";
    return 2;
  }
  session::PipelineOptions o;
  o.redetect = a.redetect;
  o.threads = a.threads;
  o.detect.subPixHalfWindow = a.subpix;
  o.detect.maxImagePixels = static_cast<int64_t>(a.maxImageMpixels * 1e6);
  o.allowOutsideImages = a.allowOutsideImages;
  session::PipelineReport r;
  ConsoleProgress progress;
  if (Status st = session::detectSession(*s, a.session, o, r, progress, StopToken()); !st) {
    std::cerr << "error: " << st.message() << "\n";
    return 2;
  }
  for (const auto& m : r.messages) std::cerr << "warning: " << m << "\n";
  if (Status st = session::saveSession(a.session, *s); !st) {
    std::cerr << "error: " << st.message() << "\n";
    return 2;
  }
  std::cout << a.session << ": " << r.detected << " detected, " << r.rejected << " rejected, "
            << r.excluded << " excluded, " << r.pending << " pending\n";
  return r.detected > 0 ? 0 : 1;
}

}  // namespace

void registerDetectCommand(CLI::App& app, CommandContext& context) {
  auto a = std::make_shared<DetectArgs>();
  CLI::App* cmd = app.add_subcommand(
      "detect", "Detect the target in every image of a session (written back to it)");
  cmd->add_option("session", a->session, "session file")->required();
  cmd->add_option("--threads", a->threads, "detection threads (0: all cores)");
  cmd->add_option("--subpix-window", a->subpix, "cornerSubPix half window in px (0: automatic)");
  cmd->add_flag("--allow-outside-images", a->allowOutsideImages,
                "open images outside the session folder (only for a session you trust)");
  cmd->add_option("--max-image-mpixels", a->maxImageMpixels,
                  "refuse images whose header declares more megapixels (default 50)")
      ->check(CLI::Range(0.001, 1e4));
  cmd->callback([a, &context] { context.exitCode = runDetect(*a); });
}

}  // namespace hew::cli
