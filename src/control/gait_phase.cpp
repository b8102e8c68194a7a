#include "gaittune/control/gait_phase.hpp"

#include <utility>

namespace gaittune {

void GaitPhaseMachine::reset(double time, int stancePair) {
  const int s = stancePair & 1;
  pair_[s] = PairPhase::Stance;
  pair_[1 - s] = PairPhase::Swing;
  start_ = {time, time};
  tdTime_ = {time, time};
  loTime_ = {time, time};
  lastStance_ = {0, 0};
  firmSince_ = {-1, -1};
  deb_.fill(true);  // starts standing on four feet
  rawLast_.fill(true);
  rawSince_.fill(time);
  vzLast_ = 0;
  tofSinceTouchdown_ = false;
  flightTofDone_ = false;
  steps_ = noFlight_ = 0;
  ev_ = {};
}

void GaitPhaseMachine::enter(int p, PairPhase ph, double t) {
  if ((ph == PairPhase::Swing) && onGround(p)) {
    lastStance_[p] = t - tdTime_[p];
    loTime_[p] = t;
    ev_.liftoff[p] = true;
  }
  if (ph == PairPhase::Touchdown) tdTime_[p] = t;
  if (ph == PairPhase::Extend) ev_.extend[p] = true;
  if (ph == PairPhase::Stance) ev_.firm[p] = true;
  pair_[p] = ph;
  start_[p] = t;
  firmSince_[p] = -1;
}

const PhaseEvents& GaitPhaseMachine::update(const PhaseInput& in) {
  ev_ = {};
  const double t = in.time;
  // Debounce each foot: a change of the raw flag must persist for t_.debounce.
  for (int f = 0; f < 4; ++f) {
    if (in.contact[f] != rawLast_[f]) {
      rawLast_[f] = in.contact[f];
      rawSince_[f] = t;
    }
    if (rawLast_[f] != deb_[f] && t - rawSince_[f] >= t_.debounce - 1e-12) deb_[f] = rawLast_[f];
  }
  for (int p = 0; p < 2; ++p) {
    const int o = 1 - p;
    const auto& ft = kPairFeet[p];
    const bool any = deb_[ft[0]] || deb_[ft[1]];
    const bool both = deb_[ft[0]] && deb_[ft[1]];
    switch (pair_[p]) {
      case PairPhase::Swing:
        if ((!onGround(o) && loTime_[o] > loTime_[p]) ||
            (onGround(o) && t - tdTime_[o] >= in.expectedStance - t_.extendLead))
          enter(p, PairPhase::Extend, t);
        break;
      case PairPhase::Extend:
        if (any) {
          enter(p, PairPhase::Touchdown, t);
          ev_.touchdown[p] = true;
          ++steps_;
          if (!tofSinceTouchdown_) {
            ev_.noFlight = true;
            ++noFlight_;
          }
          tofSinceTouchdown_ = false;
          if (onGround(o)) enter(o, PairPhase::Swing, t);  // no flight: lift the other pair now
        }
        break;
      case PairPhase::Touchdown:
      case PairPhase::Stance: {
        const double since = t - tdTime_[p];
        if (!any && since >= t_.minStance) {
          enter(p, PairPhase::Swing, t);
          break;
        }
        if (pair_[p] == PairPhase::Touchdown) {
          const bool holding = both && in.slip[ft[0]] < t_.firmSlipSpeed && in.slip[ft[1]] < t_.firmSlipSpeed;
          if (holding && firmSince_[p] < 0) firmSince_[p] = t;
          if (!holding) firmSince_[p] = -1;
          if ((holding && t - firmSince_[p] >= t_.firmTime - 1e-12) || since >= t_.firmMaxTime)
            enter(p, PairPhase::Stance, t);
        }
        break;
      }
    }
  }
  // TOF: vertical velocity crossing zero downward while no pair holds the ground.
  if (inFlight()) {
    if (!flightTofDone_ && vzLast_ > 0 && in.vz <= 0) {
      ev_.tof = true;
      flightTofDone_ = true;
      tofSinceTouchdown_ = true;
    }
  } else {
    flightTofDone_ = false;
  }
  vzLast_ = in.vz;
  return ev_;
}

void GaitPhaseMachine::memory(double time, double* m) const {
  for (int p = 0; p < 2; ++p) {
    m[4 * p + 0] = time - start_[p];
    m[4 * p + 1] = time - tdTime_[p];
    m[4 * p + 2] = time - loTime_[p];
    m[4 * p + 3] = lastStance_[p];
  }
}

void GaitPhaseMachine::setMemory(double time, const double* m) {
  for (int p = 0; p < 2; ++p) {
    start_[p] = time - m[4 * p + 0];
    tdTime_[p] = time - m[4 * p + 1];
    loTime_[p] = time - m[4 * p + 2];
    lastStance_[p] = m[4 * p + 3];
  }
}

void GaitPhaseMachine::mirror() {
  std::swap(pair_[0], pair_[1]);
  std::swap(start_[0], start_[1]);
  std::swap(tdTime_[0], tdTime_[1]);
  std::swap(loTime_[0], loTime_[1]);
  std::swap(lastStance_[0], lastStance_[1]);
  std::swap(firmSince_[0], firmSince_[1]);
  for (int f : {0, 2}) {  // lf <-> rf, lh <-> rh
    std::swap(deb_[f], deb_[f + 1]);
    std::swap(rawSince_[f], rawSince_[f + 1]);
    std::swap(rawLast_[f], rawLast_[f + 1]);
  }
}

bool GaitPhaseMachine::sameMode(const GaitPhaseMachine& o) const {
  return pair_ == o.pair_ && deb_ == o.deb_ && rawLast_ == o.rawLast_ && tofSinceTouchdown_ == o.tofSinceTouchdown_ &&
         flightTofDone_ == o.flightTofDone_ && ((firmSince_[0] < 0) == (o.firmSince_[0] < 0)) &&
         ((firmSince_[1] < 0) == (o.firmSince_[1] < 0));
}

GaitPhase GaitPhaseMachine::phase() const {
  bool anyTd = false, anyStance = false, lifting = false;
  for (int p = 0; p < 2; ++p) {
    anyTd |= pair_[p] == PairPhase::Touchdown;
    anyStance |= pair_[p] == PairPhase::Stance;
    if (!onGround(p)) lifting |= deb_[kPairFeet[p][0]] || deb_[kPairFeet[p][1]];
  }
  if (anyTd) return GaitPhase::Touchdown;
  if (lifting) return GaitPhase::Liftoff;
  if (anyStance) return GaitPhase::Stance;
  return GaitPhase::Flight;
}

}  // namespace gaittune
