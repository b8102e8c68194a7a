#include "gaittune/control/gait_phase.hpp"

#include <algorithm>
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
  debTime_.fill(time);
  slowSince_.fill(time);
  slipLast_.fill(0);
  vzLast_ = 0;
  tofSinceTouchdown_ = false;
  flightTofDone_ = false;
  steps_ = noFlight_ = 0;
  ev_ = {};
}

void GaitPhaseMachine::enter(int p, PairPhase ph, double t) {
  const double a = std::clamp((t - (now_ - dtNow_)) / dtNow_, 1e-9, 1.0);
  if (ev_.oldShare <= 0 || a < ev_.oldShare) ev_.oldShare = a;  // the old law holds until the earliest event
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

double GaitPhaseMachine::eventTime(double tEv, double t, double dt) const { return std::clamp(tEv, t - dt + 1e-12, t); }

const PhaseEvents& GaitPhaseMachine::update(const PhaseInput& in) {
  ev_ = {};
  const double t = in.time, dt = in.dt;
  now_ = t;
  dtNow_ = dt;
  // Debounce each foot: a change of the raw flag must persist for t_.debounce.
  for (int f = 0; f < 4; ++f) {
    if (in.contact[f] != rawLast_[f]) {
      rawLast_[f] = in.contact[f];
      rawSince_[f] = t - std::clamp(in.contactLag[f], 0.0, dt);
    }
    if (rawLast_[f] != deb_[f] && t - rawSince_[f] >= t_.debounce - 1e-12) {
      deb_[f] = rawLast_[f];
      debTime_[f] = eventTime(rawSince_[f] + t_.debounce, t, dt);
    }
    // Slip below firm_slip_speed since (interpolated crossing).
    const bool slow = in.slip[f] < t_.firmSlipSpeed, wasSlow = slipLast_[f] < t_.firmSlipSpeed;
    if (slow && !wasSlow) {
      const double a = (slipLast_[f] - t_.firmSlipSpeed) / std::max(1e-12, slipLast_[f] - in.slip[f]);
      slowSince_[f] = t - dt + std::clamp(a, 0.0, 1.0) * dt;
    }
    slipLast_[f] = in.slip[f];
  }
  for (int p = 0; p < 2; ++p) {
    const int o = 1 - p;
    const auto& ft = kPairFeet[p];
    const bool any = deb_[ft[0]] || deb_[ft[1]];
    const bool both = deb_[ft[0]] && deb_[ft[1]];
    switch (pair_[p]) {
      case PairPhase::Swing:
        // (In flight the extension starts at TOF, below.)
        if (onGround(o) && t - tdTime_[o] >= in.expectedStance + t_.extendLead)
          enter(p, PairPhase::Extend, eventTime(tdTime_[o] + in.expectedStance + t_.extendLead, t, dt));
        break;
      case PairPhase::Extend:
        if (any) {
          double tEv = t;
          for (int f : ft)
            if (deb_[f]) tEv = std::min(tEv, debTime_[f]);
          tEv = eventTime(tEv, t, dt);
          enter(p, PairPhase::Touchdown, tEv);
          ev_.touchdown[p] = true;
          ++steps_;
          if (!tofSinceTouchdown_) {
            ev_.noFlight = true;
            ++noFlight_;
          }
          tofSinceTouchdown_ = false;
          if (onGround(o)) enter(o, PairPhase::Swing, tEv);  // no flight: lift the other pair now
        }
        break;
      case PairPhase::Touchdown:
      case PairPhase::Stance: {
        const double since = t - tdTime_[p];
        if (!any && since >= t_.minStance) {
          const double tOff = std::max({debTime_[ft[0]], debTime_[ft[1]], tdTime_[p] + t_.minStance});
          enter(p, PairPhase::Swing, eventTime(tOff, t, dt));
          break;
        }
        if (pair_[p] == PairPhase::Touchdown) {
          const bool holding = both && in.slip[ft[0]] < t_.firmSlipSpeed && in.slip[ft[1]] < t_.firmSlipSpeed;
          if (holding && firmSince_[p] < 0)
            firmSince_[p] = std::max({debTime_[ft[0]], debTime_[ft[1]], slowSince_[ft[0]], slowSince_[ft[1]]});
          if (!holding) firmSince_[p] = -1;
          if (holding && t - firmSince_[p] >= t_.firmTime - 1e-12)
            enter(p, PairPhase::Stance, eventTime(firmSince_[p] + t_.firmTime, t, dt));
          else if (since >= t_.firmMaxTime)
            enter(p, PairPhase::Stance, eventTime(tdTime_[p] + t_.firmMaxTime, t, dt));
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
      // The pair that has swung longer extends from the (interpolated) TOF on.
      const int p = loTime_[0] <= loTime_[1] ? 0 : 1;
      if (pair_[p] == PairPhase::Swing) {
        const double a = vzLast_ / std::max(1e-12, vzLast_ - in.vz);
        enter(p, PairPhase::Extend, t - dt + std::clamp(a, 0.0, 1.0) * dt);
        ev_.extend[p] = true;
      }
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
    std::swap(debTime_[f], debTime_[f + 1]);
    std::swap(slowSince_[f], slowSince_[f + 1]);
    std::swap(slipLast_[f], slipLast_[f + 1]);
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
