// What a player does when the server answers SR_SHOT_IMPOSSIBLE (the noisy shot violated the
// preconditions) or refuses a shot (SR_BAD_PARAMS). FastFiz's client (spec §13, §14) calls
// AIBase::reComputeShot and resubmits; reComputeShot's default returns the same shot, and after
// 10 retries it concedes. The server draws fresh noise for every attempt, so the same shot
// resubmitted is a new trial. One policy serves the JSON agent, the XML-RPC agent and the
// in-process games of eval and selfplay, so an eval figure is what a tournament would produce.
#pragma once

namespace ghostball::agent {

enum class RetryAction {
  kResubmit,     // the same shot again
  kDecideAgain,  // ask the player for a new decision on the same state
  kConcede,
};

struct RetryPolicy {
  enum class Recompute {
    kSameShot,     // AIBase::reComputeShot's default (FastFiz's reference client)
    kDecideAgain,  // the player decides again, e.g. one that remembers its failures
  };
  Recompute recompute = Recompute::kSameShot;
  int max_retries = 10;  // resubmissions after the first submission, then a concession

  // After the `impossible`-th SR_SHOT_IMPOSSIBLE on one state (1 for the first).
  RetryAction afterImpossible(int impossible) const {
    if (impossible > max_retries) return RetryAction::kConcede;
    return recompute == Recompute::kSameShot ? RetryAction::kResubmit : RetryAction::kDecideAgain;
  }
  // After SR_SHOT_IMPOSSIBLE on a submission that was itself a concession the server cannot
  // refuse; and after SR_BAD_PARAMS: the server would refuse the same shot again.
  static RetryAction afterRefused() { return RetryAction::kConcede; }
  // The most submissions one decided turn can take before the concession.
  int maxSubmissions() const { return 1 + max_retries; }
};

}  // namespace ghostball::agent
