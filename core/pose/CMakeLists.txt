# Camera/object pose from one image (thesis chapter 4): weak-perspective (POSIT) and
# paraperspective iterations for points and lines, coplanar two-branch strategy,
# nonlinear refinement with Ceres, OpenCV solvePnP as the peer, and the section 4.10 study.
hew_core_library(pose
  SOURCES
    PinholeIntrinsics.cpp PoseTypes.cpp OrthogonalRotation.cpp Reprojection.cpp
    detail/PointIteration.cpp detail/CoplanarRoots.cpp detail/PointPoseCommon.cpp
    WeakPerspectivePose.cpp ParaperspectivePose.cpp LinePose.cpp NonlinearPose.cpp
    OpenCvPose.cpp GaussNewtonRefinement.cpp PoseSolver.cpp PoseStudy.cpp PoseStudyNumbers.cpp
    PoseStudySummary.cpp PoseStudyClaims.cpp PoseStudyConvergenceClaims.cpp
    PoseStudyCoplanarClaims.cpp
  DEPS hew::geometry Ceres::ceres ${OpenCV_LIBS})
