# Bounds that CI asserts on `hallway replay ../shared/datasets/aces --bag ../shared/datasets/bags/aces.orig.bag`
# (the same recording as aces.clf, read from its ROS 1 bag; docs/replay.md "ROS bags"), every variant.
# The bag states its beams pi/179 rad apart where CARMEN's FLASER convention puts 180 beams 1 deg apart,
# and its odometry at 159 scans differs from the .clf's FLASER odometry, so its figures differ from
# replay_aces.yaml's by a few millimetres (docs/replay.md gives both).
#
# Measured 2026-12-21 (LocalizerConfig defaults, map 0.05 m from the even keyframes, --odom-sample latest):
#   odometry     APE 9.9002 m 30.972 deg, relations 0.5496 m 2.323 deg, matching rate 0.048
#   csm          APE 0.0580 m 0.743 deg, relations 0.0414 m 0.424 deg, matching rate 0.871
#   csm_linefit  APE 0.0595 m 1.058 deg, relations 0.0413 m 0.552 deg, matching rate 0.863
#   icp_ransac   APE 0.0955 m 0.765 deg, relations 0.0468 m 0.551 deg, matching rate 0.842
#   csm_info     APE 0.0622 m 0.782 deg, relations 0.0411 m 0.435 deg, matching rate 0.868
dataset: aces
margin: "Set from the measurement of 2026-12-21: accuracy bounds = measured x 1.25, matching rate >= measured - 0.05; every variant scores every relation it scored then."
odometry:
  min_relations_count: 1277
csm:
  min_relations_count: 1277
  max_ape_rmse_translation_m: 0.0725
  max_ape_rmse_rotation_deg: 0.929
  max_relations_translation_mean_m: 0.0518
  max_relations_rotation_mean_deg: 0.529
  min_matching_rate: 0.821
csm_linefit:
  min_relations_count: 1277
  max_ape_rmse_translation_m: 0.0743
  max_ape_rmse_rotation_deg: 1.32
  max_relations_translation_mean_m: 0.0516
  max_relations_rotation_mean_deg: 0.69
  min_matching_rate: 0.813
icp_ransac:
  min_relations_count: 1277
  max_ape_rmse_translation_m: 0.119
  max_ape_rmse_rotation_deg: 0.956
  max_relations_translation_mean_m: 0.0585
  max_relations_rotation_mean_deg: 0.689
  min_matching_rate: 0.792
csm_info:
  min_relations_count: 1277
  max_ape_rmse_translation_m: 0.0778
  max_ape_rmse_rotation_deg: 0.978
  max_relations_translation_mean_m: 0.0514
  max_relations_rotation_mean_deg: 0.544
  min_matching_rate: 0.818
