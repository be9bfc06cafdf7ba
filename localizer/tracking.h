// Tracking health shared by the matching variants: the belief with its covariance, eq 2's motion
// prior for the matcher, the gate that refuses an unreliable match, the lost/found states with a
// widened search, the check of the odometry the prior is built on, and recovery by the whole-map
// search (global_localization.h).
//
// Eq 2, p(x_t | x_{t-1}, z_t, u) ∝ p(z_t | x_t, m) p(x_t | x_{t-1}, u), is read with a Gaussian
// motion prior: every matching variant keeps a belief (pose, P), and per scan P is propagated
// through the odometry increment with the odometry noise model (pose_fusion.h): P⁻ = J P Jᵀ + Q(u).
// The prediction with covariance P⁻ is the p(x_t | x_{t-1}, u) handed to the matcher. The paper
// has no gate, no lost state, no check of the odometry and no recovery: those are this project's,
// each described where it is declared below (GateConfig, OdometryCheckConfig, RecoveryConfig).
// Figures measured while choosing their defaults: docs/measured-notes.md.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "correlative_scan_matcher.h"
#include "pose2.h"
#include "pose_fusion.h"

namespace hallway::localizer {

// The states, one per scan (Tracker::state, per_scan.csv's `state`), and their transitions:
//
//        ┌──────── agree clear_after ────────┐
//        v                                    │
//   tracking ── disagree / out of reach ──> odometry_suspect
//      │  ^                                   │
//      │  └─── accepted ───┐                  │ rejected
//      v rejected          │                  v
//   rejected ── lost_after_rejections, or nominal σ(P⁻) > lost_translation_sigma_m ──> lost
//                                                                               │
//   tracking <── found_after_scans agreeing candidates, or a whole-map fix ─────┘
enum class TrackState { kTracking, kOdometrySuspect, kRejected, kLost };
const char* track_state_name(TrackState state);  // "tracking", "odometry_suspect", "rejected", "lost"
// The scan's match was accepted (tracking, with the odometry trusted or suspect).
inline bool is_tracking(TrackState state) {
  return state == TrackState::kTracking || state == TrackState::kOdometrySuspect;
}

// Odometry that is checked. The odometry is eq 2's prior, and real odometry lies: a sign lost
// while reversing, an encoder that stalls, a pose that jumps. Each scan checks it:
//   1. reach: an increment farther (or turned more) than the robot can go in the time since the
//      last scan (max speed × Δt plus a floor) is suspect at once; it is still used (a real log
//      has true increments whose stamps lie), but the widening below, which grows with the
//      increment, lets the scan move the pose by its size;
//   2. agreement: an accepted match farther than check.mahalanobis from the nominal prediction
//      (√(νᵀ (P⁻ + R)⁻¹ ν), P⁻ from the odometry's own noise model) disagrees with the odometry;
//      a rejected scan disagrees too (it does not fit where the odometry put it). A MAP match
//      between screen_mahalanobis and mahalanobis is judged by a match of the likelihood alone,
//      since the prior's pull shrinks a MAP match toward the prediction;
//   3. fit: a lie the prior holds the match to shows in the fit, not in the distance (a MAP
//      match stays near the prediction and fits worse). The matching rate of the agreeing matches
//      is followed by a running norm p; a match more than fit_sigmas binomial σ = √(p(1−p)/n)
//      below it (n the scan's endpoints) is checked by a match of the likelihood alone in the same
//      window. When that one fits as usual (within one σ of p) and fit_sigmas σ better, the scan
//      says where it is: the odometry is suspect at once and accept_map() takes that match. A
//      scan that fits poorly everywhere (people, glass, a badly mapped stretch) proves nothing,
//      and a bare corridor's equal peaks never fit clearly better. Likewise a match that fits as
//      usual farther than check 2 allows is proof alone. The σ scales with the fit: on a log
//      whose scans fit at 0.98 a drop of 0.05 is a lie, on one that fits at 0.6 it is noise.
// A failed reach check, a proof (check 3), or suspect_after disagreeing scans among the last
// window_scans, makes the variant odometry_suspect: the prediction's covariance gains
// D = diag(σ², σ², σθ²) per scan (σ = sigma_per_m · |increment| + translation_sigma_m, σθ
// likewise), which widens eq 2's prior and the gate's jump rule, and the search window grows to
// the suspect window. (The jump rule is widened, not waived: waived, a variant started off its
// pose accepted wrong local fits and was never lost.) A variant that fuses the prediction (eq 10,
// csm_info's Kalman update) then trusts the scan where it sees, and the odometry only where the
// scan is blind. clear_after consecutive agreeing scans (judged against the nominal model, so the
// widening cannot clear itself) end the suspicion; while suspect, a scan whose matching rate at
// the prediction is within clear_rate_margin of the match's also agrees (the wider search finds
// peaks the scan cannot tell from the prediction, so judged by distance alone the suspicion can
// feed itself).
struct OdometryCheckConfig {
  bool enabled = true;
  double max_speed_mps = 1.5;                      // reach: faster than this is out of reach ...
  double max_turn_rate_rad_s = deg_to_rad(360.0);  // ... or turning faster than this ...
  double reach_floor_m = 0.02;                     // ... beyond these floors per increment
  double reach_floor_rad = deg_to_rad(5.0);
  double mahalanobis = 3.0;  // a good match farther than this from the nominal prediction disagrees
  // A MAP match between this and `mahalanobis` is checked again by a match of the likelihood alone
  // (the prior holds a MAP match near the prediction: the lie shows only without it); 0: always.
  double screen_mahalanobis = 1.5;
  int window_scans = 5;  // suspect: suspect_after disagreeing among the last window_scans
  int suspect_after = 3;
  int clear_after = 10;             // consecutive agreeing scans end the suspicion
  double clear_rate_margin = 0.05;  // while suspect: agreeing if the scan fits the prediction this nearly
  // Check 3 (fit): a match fitting fit_sigmas binomial σ below the norm is checked by a match of
  // the likelihood alone, which, fitting within one σ of the norm and fit_sigmas σ better, is
  // proof that the odometry is wrong. 0: off. This and fit_norm_gain were chosen on ACES and
  // reported on Intel: a smaller fit_sigmas moved icp_ransac along ACES's bare corridor, a smaller
  // gain let a stretch whose fit falls slowly look like a lie.
  double fit_sigmas = 4.0;
  double fit_norm_gain = 0.3;         // weight of an agreeing match's rate in the running norm (others: a fifth)
  double sigma_per_m = 1.0;           // D's σ per metre of reported motion (1: off by its own size)
  double translation_sigma_m = 0.05;  // D's σ floor per scan
  double rotation_sigma_per_rad = 1.0;
  double rotation_sigma_rad = deg_to_rad(1.0);
  double linear_window_m = 0.6;  // ± search window while suspect (at least the tracking window)
  double angular_window_rad = deg_to_rad(15.0);
};

// Reach (check 1 above), one home for the tracker and a replay's check of the log itself: an
// increment farther or more turned than max speed and turn rate allow since the last stamp, beyond
// the floors. Stamps lie too (a real log's stamps step back and often come far closer together than
// its period), so Δt is at least the period seen so far (a running mean of the positive steps);
// without two finite stamps and a period, nothing is out of reach.
class ReachCheck {
 public:
  explicit ReachCheck(const OdometryCheckConfig& config) : config_(config) {}
  void reset();
  // Whether increment, ending at stamp_s, is out of reach; learns the period from the step.
  bool out_of_reach(const Pose2& increment, double stamp_s);
  // The stamp the next increment starts from (NaN keeps the last one).
  void saw(double stamp_s);

 private:
  OdometryCheckConfig config_;
  double stamp_s_ = std::numeric_limits<double>::quiet_NaN();
  double period_s_ = std::numeric_limits<double>::quiet_NaN();
};

// Gate. A match is accepted only when all of these hold:
//   1. score ≥ min_score and matching rate ≥ min_matching_rate: enough of the scan lies on the map;
//   2. the match's largest translation σ ≤ max_translation_sigma_m: the score surface has a peak;
//   3. the jump is plausible: √(νᵀ (P⁻ + R)⁻¹ ν) ≤ max_mahalanobis, ν = match ⊖ prediction,
//      R the match's covariance.
// A rejected match leaves the belief at the prediction (P keeps growing), and the scan is marked
// rejected. Rule 3 is what catches a jump to a wrong corridor peak; rules 1-2 catch scans that do
// not fit the map at all (a blinded lidar, a place that is not in the map).
//
// Lost and found. After lost_after_rejections consecutive rejections, or when the predicted
// translation σ exceeds lost_translation_sigma_m, the variant is lost: it searches a wider window
// (lost_linear_window_m, lost_angular_window_rad) around the prediction, and the prior is widened
// by the window (P⁻ + diag(window², window², angular window²)): a lost tracker's prediction is known
// to be off, so the prior may only break ties, not hold the pose. The Mahalanobis rule is waived.
// A match that passes rules 1-2 with margin (score and matching rate found_margin above the
// minimums) is a candidate; the tracker is found, and tracking again, when found_after_scans
// consecutive candidates agree with each other through the odometry (each within
// found_agreement_m and found_agreement_rad of the previous candidate ⊕ the odometry increment).
// One good-looking match in a building of repeated corridors is no proof: several that move as
// the wheels say are much harder to fake. While lost the output is the prediction.
struct GateConfig {
  double min_score = 0.25;                            // mean likelihood of the endpoints at the match, [0, 1]
  double min_matching_rate = 0.30;                    // endpoints within one cell of an occupied cell, [0, 1]
  double max_translation_sigma_m = 0.5;               // largest σ of the match's translation covariance
  double max_mahalanobis = 5.0;                       // jump against P⁻ + R (√ of χ², 3 dof: 5 ≈ p 1e-5)
  int lost_after_rejections = 10;                     // consecutive rejected scans
  double lost_translation_sigma_m = 0.5;              // predicted σ (largest, translation) beyond which it is lost
  double lost_linear_window_m = 2.0;                  // ± search window while lost
  double lost_angular_window_rad = deg_to_rad(45.0);  // ±
  double found_margin = 0.10;                         // found: score and matching rate this much above the minimums
  int found_after_scans = 3;                          // consecutive candidates that agree through the odometry
  double found_agreement_m = 0.10;                    // ... within this translation
  double found_agreement_rad = deg_to_rad(2.0);       // ... and this rotation
};

// Recovery (Recovery below). A lost variant with a whole-map search (global_localization.h) also
// asks it, every every_scans scans, where its current scan and the history_scans before it (joined
// by the odometry) fit; on a *found* verdict it re-initialises there (Tracker::relocalize), with the
// fix's covariance, and tracks on. An *ambiguous* verdict changes nothing: the variant stays lost
// and asks again with a longer history. A variant started without a pose (reset_unknown) is lost
// from the first scan and has no prediction worth a local search: only a found verdict ends that
// state. A kidnapped robot is often not lost at all: carried from one straight corridor into
// another, its scans fit the predicted corridor well and the gate accepts them (a confident wrong
// pose). With check_every_scans the whole-map search also challenges a tracking variant; a found
// fix far from the prediction that the next check confirms through the odometry re-initialises it
// (two agreeing found fixes: one wrong verdict, which the search gives now and then, does not move
// a variant that tracks correctly).
// The history is joined by the odometry only as far back as the odometry was trusted: a scan that
// arrived while the tracker held the odometry suspect ends it (that scan and the ones before are
// left out), so the search never fits a cloud that a frozen or lying odometry has smeared (the
// replay test replay_intel_odometry_freeze holds the case that showed it).
struct RecoveryConfig {
  bool enabled = true;     // a lost variant asks the whole-map search (when it has one)
  int history_scans = 10;  // scans before the current one joined into the query
  int every_scans = 5;     // while lost, one search every this many scans
  // While tracking, one search every this many scans (0: never): a found fix far from the
  // prediction (beyond the search's distinct_m / distinct_rad) whose refined score is clearly
  // better than the prediction's (GlobalLocalizer::clearly_better), confirmed by the next check
  // within confirm_m / confirm_rad through the odometry, re-initialises the variant there.
  int check_every_scans = 0;
  double confirm_m = 0.3;
  double confirm_rad = deg_to_rad(5.0);
  // While lost (after tracking), a found fix counts only when the next search confirms it within
  // confirm_m / confirm_rad through the odometry. Off by default: chosen on ACES, where it made the
  // APE under a frozen odometry worse, though on Intel it helps.
  bool confirm_lost_fixes = false;
  double fix_translation_sigma_m = 0.10;  // belief σ after a fix
  double fix_rotation_sigma_rad = deg_to_rad(2.0);
};

struct MatchEvidence {
  bool ok = false;  // the matcher produced a pose
  Pose2 pose;
  double score = 0.0;
  double matching_rate = 0.0;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // R
  // Rule 2 applies to a search's answer (CSM), whose spread says the peak is not unique. ICP leaves
  // a degenerate direction at its start, so its large variance there is no sign of a wrong answer.
  bool spread_matters = true;
  // The matching rate of the scan at the predicted pose (negative: not measured). While the
  // odometry is suspect, a scan that fits there within check.clear_rate_margin of the match
  // agrees with the odometry whatever the match's distance (the wider search may find another
  // peak that the scan cannot tell from the prediction).
  double matching_rate_at_prediction = -1.0;
  // The match of the likelihood alone (no prior, same window), when the variant made one for the
  // odometry check (Tracker::wants_likelihood_match): the prior's pull shrinks a MAP match toward
  // the prediction, so the check judges this one instead.
  struct LikelihoodMatch {
    bool ok = false;  // made, and the matcher produced a pose
    Pose2 pose = Pose2{};
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    double matching_rate = 0.0;
  };
  LikelihoodMatch likelihood = {};
  // The matching rate of the MAP match of the likelihood match's objective, when the match above
  // is of another (ICP); negative: the match's own.
  double map_matching_rate = -1.0;
  int endpoints = 0;  // the scan's endpoints the matching rates count (the fit check's n)
};

struct GateVerdict {
  bool accepted = false;
  double mahalanobis = 0.0;
  const char* reason = "";  // why rejected: "no match", "score", "matching rate", "spread", "jump"
};

// Rules 1-3 of the gate (lost: 1-2 with found_margin added to the minimums, no rule 3).
GateVerdict gate_match(const MatchEvidence& match, const GaussianPose& predicted, bool lost, const GateConfig& config);

// The belief and the state machine. Variants call predict(), search with match_options(),
// gate(), then accept() (only after a gate that accepted) or reject(); any other order throws
// std::logic_error: the order is enforced, not a convention.
class Tracker {
 public:
  Tracker(const GateConfig& gate, const OdometryNoiseModel& odometry, const OdometryCheckConfig& check = {})
      : gate_(gate), odometry_(odometry), check_(check), reach_(check) {}

  void reset(const Pose2& T_map_base, const Pose2& odom, const Eigen::Matrix3d& covariance);
  // Starts without a pose: lost, with no local search worth making (unknown() until relocalize).
  void reset_unknown(const Pose2& odom);
  // A whole-map fix: the belief is pose with covariance at odometry pose odom, tracking again.
  void relocalize(const Pose2& pose, const Pose2& odom, const Eigen::Matrix3d& covariance);
  bool unknown() const { return unknown_; }
  // The prediction predict(odom) would make, without changing the state.
  Pose2 prediction_at(const Pose2& odom) const;
  // The prediction at odometry pose odom (the scan's stamp, for the reach check; NaN: unchecked):
  // last belief ⊕ increment, P⁻ = J P Jᵀ + Q (+ D while the odometry is suspect).
  const GaussianPose& predict(const Pose2& odom, double stamp_s = std::numeric_limits<double>::quiet_NaN());
  const GaussianPose& predicted() const { return predicted_; }
  // The matcher's options for this scan: eq 2's prior P⁻ and, while lost or suspect, the wider window.
  MatchOptions match_options() const;
  // Rules 1-3 against P⁻, and the odometry check's verdict on this scan (against the nominal P⁻).
  GateVerdict gate(const MatchEvidence& match);
  // Whether the check wants a match of the likelihood alone beside this MAP match (after predict).
  bool wants_likelihood_match(const MatchEvidence& match) const;
  // The belief after an accepted match (the variant's own rule makes the posterior). While lost,
  // an accepted match is a candidate, and the belief stays at the prediction until the candidates
  // agree (see above).
  void accept(const GaussianPose& posterior);
  // accept() of a MAP match (eq 2): pose with the prior's and the match's information added,
  // (P⁻⁻¹ + R⁻¹)⁻¹. Taking R alone would forget, at every scan, what the prior contributed, and
  // along a bare corridor R is about the window's spread: the next prior would then be too weak to
  // hold the pose between equal peaks.
  void accept_map(const Pose2& pose, const Eigen::Matrix3d& R);
  // After gate(): the MAP match fits worse than usual and the match of the likelihood alone fits as
  // usual, clearly better (the odometry check's fit test). accept_map() then takes that match.
  bool fits_elsewhere() const { return elsewhere_; }
  // A refused match: the belief stays at the prediction.
  void reject();

  bool lost() const { return state_ == TrackState::kLost; }
  // The state of the last scan: suspect only while tracking (rejected and lost say more).
  TrackState state() const {
    return state_ == TrackState::kTracking && suspect_ ? TrackState::kOdometrySuspect : state_;
  }
  bool odometry_suspect() const { return suspect_; }
  const GaussianPose& belief() const { return belief_; }
  const GateConfig& gate_config() const { return gate_; }

 private:
  Pose2 increment_to(const Pose2& odom) const;  // odometry since the last prediction (identity if corrupt)
  void note_check();                            // the odometry check's verdict on this scan into the suspicion
  double fit_sigma(int endpoints) const;        // the binomial σ of a rate at the norm
  bool fit_dropped(double matching_rate, int endpoints) const;    // fit_sigmas σ below the norm
  bool fits_as_usual(double matching_rate, int endpoints) const;  // at most one σ below the norm
  void note_fit();                                                // an accepted match's rate into the norm
  enum class Phase { kIdle, kPredicted, kGated };
  void require(Phase phase, const char* call) const;
  enum class Check { kNone, kAgree, kDisagree };

  GateConfig gate_;
  OdometryNoiseModel odometry_;
  OdometryCheckConfig check_;
  Phase phase_ = Phase::kIdle;
  bool accepted_ = false;         // the last gate's verdict
  Check verdict_ = Check::kNone;  // ... and the odometry check's
  bool elsewhere_ = false;        // ... which found the scan fitting elsewhere (the likelihood match)
  bool proof_ = false;            // ... or fitting as usual far from the prediction: suspect at once
  GaussianPose elsewhere_match_;  // ... there
  bool out_of_reach_ = false;     // this scan's increment failed the reach check
  double match_rate_ = 0.0;       // the last gated match's matching rate
  double rate_norm_ = std::numeric_limits<double>::quiet_NaN();  // check 3's norm of the matching rate
  GaussianPose nominal_;  // the prediction with the odometry's own noise model only
  ReachCheck reach_;
  bool suspect_ = false;
  unsigned history_ = 0;  // the odometry check's last window_scans verdicts, bit 0 the newest
  int agreeing_ = 0;      // consecutive agreeing scans while suspect
  GaussianPose belief_, predicted_;
  Eigen::Matrix3d prior_ = Eigen::Matrix3d::Zero();  // the search's prior of this scan
  Pose2 odom_;
  TrackState state_ = TrackState::kTracking;
  bool unknown_ = false;
  int consecutive_rejections_ = 0;
  // While lost: the last candidate, the odometry at it, and how many agreeing candidates in a row.
  Pose2 candidate_, candidate_odom_;
  int candidate_hits_ = 0;
};

class GlobalLocalizer;
struct GlobalResult;

// The recent scans of a variant and its calls to the whole-map search while lost.
class Recovery {
 public:
  // global may be null (no recovery); it must outlive this object.
  Recovery(const GlobalLocalizer* global, const RecoveryConfig& config) : global_(global), config_(config) {}
  // Every scan, before the variant's own step: records the scan and, when the tracker is lost and
  // a search is due, searches; on a found verdict re-initialises the tracker at this scan. Returns
  // whether it did.
  bool step(const LaserScan& scan, const Pose2& odom, Tracker& tracker);
  void clear();
  int relocalizations() const { return relocalizations_; }
  bool ambiguous() const { return ambiguous_; }  // the last step's search answered ambiguous

 private:
  // The two jobs of step(), one per state of the tracker.
  bool search_while_lost(const Pose2& odom, Tracker& tracker);
  bool challenge(const Pose2& odom, Tracker& tracker);
  GlobalResult search();  // the current scan and its history, joined by the odometry (notes an ambiguous verdict)
  void relocalize(const Pose2& pose, const Pose2& odom, Tracker& tracker);

  const GlobalLocalizer* global_;
  RecoveryConfig config_;
  std::vector<LaserScan> scans_;  // the last history_scans + 1 scans, oldest first
  std::vector<Pose2> odom_;
  std::vector<char> doubted_;  // per scan: the tracker held the odometry suspect when it arrived
  int lost_scans_ = 0;
  int tracking_scans_ = 0;
  bool has_challenger_ = false;  // a distinct found fix awaiting confirmation by the next check
  bool has_candidate_ = false;   // while lost: a found fix awaiting confirmation by the next search
  Pose2 candidate_, candidate_odom_;
  Pose2 challenger_, challenger_odom_;
  int relocalizations_ = 0;
  bool ambiguous_ = false;
};

// Largest σ of a covariance's translation block.
double max_translation_sigma(const Eigen::Matrix3d& covariance);

}  // namespace hallway::localizer
