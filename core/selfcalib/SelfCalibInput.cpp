#include "selfcalib/SelfCalibInput.h"

#include "geometry/Rotation.h"
#include "selfcalib/EuclideanBundle.h"
#include "selfcalib/Tracks.h"
#include "session/SessionImport.h"
#include "session/SessionJson.h"
#include "session/SessionPipeline.h"
#include "targets/ImageFile.h"

#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <random>

namespace hew::selfcalib {

bool isSelfCalibFeatures(const std::string& features) {
  FeatureKind kind;
  return features == "target-corners" || parseFeatureKind(features, &kind);
}

namespace {

bool usable(const session::Sample& x) {
  return x.state != session::SampleState::Excluded && !x.image.empty();
}

// Target corners as anonymous points: detect first where a usable sample has none.
Status cornerInput(session::Session& s, const std::string& sessionPath, ProgressSink& progress,
                   const StopToken& stop, SelfCalibInput* in) {
  bool needDetect = false;
  for (const auto& x : s.samples) needDetect = needDetect || (usable(x) && !x.detection);
  if (needDetect) {
    session::PipelineReport report;
    if (Status st = session::detectSession(s, sessionPath, session::PipelineOptions(), report,
                                           progress, stop);
        !st)
      return st.code() == StatusCode::Cancelled ? st : Status::invalidInput(st.message());
  }
  std::vector<std::optional<targets::TargetDetection>> detections;
  for (const auto& x : s.samples) {
    if (!usable(x) || !x.detection || !x.detection->found) continue;
    detections.push_back(x.detection);
    in->width = x.detection->imageWidth;
    in->height = x.detection->imageHeight;
    in->baseFromGripper.push_back(x.baseFromGripper);
    in->ids.push_back(x.id);
    in->imagePaths.push_back(session::resolveImage(x.image, sessionPath));
  }
  in->tracks = cornerTracks(detections);
  return Status::ok();
}

Status featureInput(const session::Session& s, const std::string& sessionPath, FeatureKind kind,
                    ProgressSink& progress, const StopToken& stop, SelfCalibInput* in) {
  std::vector<cv::Mat> images;
  for (const auto& x : s.samples) {
    if (!usable(x)) continue;
    auto path =
        session::containedImage(x.id, x.image, sessionPath, session::imagesOutsideAllowed(s));
    if (!path) return path.status();
    auto read = targets::readImageFile(*path, cv::IMREAD_GRAYSCALE);
    if (!read) return Status::invalidInput("sample " + x.id + ": " + read.status().message());
    cv::Mat img = *read;
    in->width = img.cols;
    in->height = img.rows;
    images.push_back(img);
    in->baseFromGripper.push_back(x.baseFromGripper);
    in->ids.push_back(x.id);
    in->imagePaths.push_back(session::resolveImage(x.image, sessionPath));
  }
  FeatureTrackOptions fo;
  fo.kind = kind;
  auto t = featureTracks(images, fo, progress, stop);
  if (!t) return t.status();
  in->tracks = std::move(*t);
  return Status::ok();
}

// The session's own target-based values, for the comparison only.
void targetKnowledge(const session::Session& s, SelfCalibInput* in) {
  if (s.camera) {
    const auto& k = s.camera->intrinsics;
    in->targetIntrinsics = Intrinsics5{k.fx, k.fy, k.skew, k.cx, k.cy};
    in->targetIntrinsicsSource = s.camera->source;
  }
  if (s.result && s.result->report && s.result->report->selected >= 0) {
    const auto& r = s.result->report->results[static_cast<size_t>(s.result->report->selected)];
    if (r.ok) in->targetCameraFromGripper = r.handEye.inverse();  // handEye: gripper_from_camera
  }
}

}  // namespace

Expected<SelfCalibInput> loadSessionInput(const std::string& sessionPath,
                                          const std::string& features, ProgressSink& progress,
                                          const StopToken& stop) {
  FeatureKind kind = FeatureKind::Sift;
  const bool corners = features == "target-corners";
  if (!corners && !parseFeatureKind(features, &kind))
    return Status::invalidInput("--features must be orb, sift, akaze or target-corners");
  auto loaded = session::loadSession(sessionPath);
  if (!loaded) return Status::invalidInput(loaded.status().message());
  if (loaded->setup != handeye::Setup::EyeInHand)
    return Status::invalidInput(
        "self-calibration needs an eye-in-hand session (the camera on the gripper)");
  SelfCalibInput in;
  in.features = features;
  targetKnowledge(*loaded, &in);
  const Status st = corners ? cornerInput(*loaded, sessionPath, progress, stop, &in)
                            : featureInput(*loaded, sessionPath, kind, progress, stop, &in);
  if (!st) return st;
  return in;
}

SelfCalibInput syntheticInput(const SceneOptions& options) {
  SyntheticScene scene = makeScene(options);
  SelfCalibInput in;
  in.tracks = std::move(scene.tracks);
  in.baseFromGripper = std::move(scene.baseFromGripper);
  for (size_t i = 0; i < in.baseFromGripper.size(); ++i)
    in.ids.push_back("p" + std::to_string(i + 1));
  in.width = scene.width;
  in.height = scene.height;
  in.features = "synthetic";
  in.trueIntrinsics = scene.intrinsics;
  in.trueCameraFromGripper = scene.cameraFromGripper;
  std::mt19937 rng(options.seed + 1);
  in.initialIntrinsics = tab31Initialisation();
  in.initialCameraFromGripper = perturb(scene.cameraFromGripper, 5.0, 0.02, rng);
  return in;
}

SelfCalibOptions selfCalibOptionsFor(const SelfCalibInput& input, const SelfCalibSettings& s) {
  SelfCalibOptions o;
  o.imageWidth = input.width;
  o.imageHeight = input.height;
  o.euclideanBundle = s.euclideanBundle;
  o.initialIntrinsics = input.initialIntrinsics;
  o.initialCameraFromGripper = input.initialCameraFromGripper;
  // Feature matches keep some outliers; corners and synthetic tracks have none.
  const bool exactTracks = input.features == "target-corners" || input.features == "synthetic";
  o.bundle.huberPx = exactTracks ? 0.0 : 2.0;
  o.bundle.pixelSigma = s.pixelSigmaPx;
  o.bundle.robotRotationSigmaDeg = s.robotSigmaDeg;
  o.bundle.robotTranslationSigmaM = s.robotSigmaMm / 1000.0;
  o.projective.huberPx = o.bundle.huberPx;
  return o;
}

std::optional<TruthComparison> compareToTruth(const SelfCalibInput& input,
                                              const SelfCalibResult& result) {
  const bool truth = input.trueIntrinsics.has_value();
  const std::optional<Intrinsics5>& refK = truth ? input.trueIntrinsics : input.targetIntrinsics;
  const std::optional<geometry::Rigid3>& refX =
      truth ? input.trueCameraFromGripper : input.targetCameraFromGripper;
  if (!refK && !refX) return std::nullopt;
  TruthComparison c;
  c.againstTruth = truth;
  c.hasCameraFromGripper = refX.has_value();
  if (refX) {
    c.rotationErrorDeg =
        geometry::angleBetween(result.cameraFromGripper.rotation(), refX->rotation()) * 180.0 /
        M_PI;
    c.translationErrorMm =
        (result.cameraFromGripper.translation() - refX->translation()).norm() * 1000.0;
  }
  if (refK) {
    const Intrinsics5& t = *refK;
    const Intrinsics5& e = result.intrinsics;
    // A session's fx is positive; α_u < 0 only says the image frame is left-handed.
    const double au = truth ? e.alphaU : std::abs(e.alphaU);
    auto pct = [](double est, double tru, double scale) {
      return std::abs(est - tru) / std::abs(scale) * 100.0;
    };
    c.intrinsicsErrorPercent = {pct(au, t.alphaU, t.alphaU), pct(e.alphaV, t.alphaV, t.alphaV),
                                pct(e.skew, t.skew, t.alphaV), pct(e.uc, t.uc, t.alphaV),
                                pct(e.vc, t.vc, t.alphaV)};
  } else {
    c.intrinsicsErrorPercent = {NAN, NAN, NAN, NAN, NAN};
  }
  return c;
}

std::vector<ImageResiduals> imageResiduals(const SelfCalibInput& input,
                                           const SelfCalibResult& result) {
  std::vector<geometry::Rigid3> motions = gripperMotionsFromFirst(input.baseFromGripper);
  // The bundle's robot corrections, as it applied them (EuclideanBundle.cpp).
  if (result.bundle && result.bundle->robotCorrections.size() == motions.size())
    for (size_t i = 0; i < motions.size(); ++i)
      motions[i] = result.bundle->robotCorrections[i].inverse() * motions[i];
  std::vector<ImageResiduals> out(motions.size());
  const auto& tracks = input.tracks.tracks;
  for (size_t j = 0; j < tracks.size() && j < result.pointsInGripper.size(); ++j)
    for (size_t o = 0; o < tracks[j].images.size(); ++o) {
      const auto i = static_cast<size_t>(tracks[j].images[o]);
      if (i >= out.size()) continue;
      out[i].observedPx.push_back(tracks[j].pixels[o]);
      out[i].predictedPx.push_back(projectGripperPoint(result.intrinsics, result.cameraFromGripper,
                                                       motions[i], result.pointsInGripper[j]));
    }
  return out;
}

}  // namespace hew::selfcalib
