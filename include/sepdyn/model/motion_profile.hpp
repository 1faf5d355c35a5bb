#pragma once
/// \file
/// Prescribed motion of a base coordinate (the known kinematics beta(t) of the paper's Eq. 9-11),
/// with exact first and second derivatives.

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace sepdyn {

/// Value, rate and acceleration of a prescribed coordinate at one instant.
struct ProfileSample {
  double value = 0.0;         ///< coordinate (m or rad)
  double rate = 0.0;          ///< first time derivative
  double acceleration = 0.0;  ///< second time derivative
};

/// A motion profile: a sum of primitive terms (polynomial, sine, smooth ramp, table spline),
/// given either on the coordinate itself or on its rate.
///
/// Given on the rate (`of_rate`), the coordinate is `initial + integral_0^t rate`, computed in
/// closed form for every primitive, so `betad = sin(pi t)` is written as it reads.
class MotionProfile {
 public:
  /// sum_k c[k] t^k.
  struct Polynomial {
    std::vector<double> c;
  };
  /// amplitude * sin(angular_frequency t + phase).
  struct Sine {
    double amplitude = 0.0, angular_frequency = 0.0, phase = 0.0;
    double cos_phase = 1.0, sin_phase = 0.0;  ///< of `phase`, for the integral (set by sine())
  };
  /// From `from` to `to` over [start, start + duration] along the C2 quintic smoothstep
  /// s(u) = 10u^3 - 15u^4 + 6u^5; constant outside.
  struct SmoothRamp {
    double from = 0.0, to = 0.0, start = 0.0, duration = 1.0;
  };
  /// Natural cubic spline through (time[i], value[i]); holds the end values outside the table.
  struct Table {
    std::vector<double> time, value;
    std::vector<double> second_derivative;  ///< spline moments, filled by MotionProfile::table
    std::vector<double> integral;           ///< integral from time[0] to time[i]
  };
  using Term = std::variant<Polynomial, Sine, SmoothRamp, Table>;

  MotionProfile() = default;

  /// Constant coordinate.
  static MotionProfile constant(double value);
  /// initial + rate t.
  static MotionProfile constant_rate(double initial, double rate);
  /// sum_k coefficients[k] t^k (e.g. {0, 0, 0, k/6}: an acceleration growing as k t).
  static MotionProfile polynomial(std::vector<double> coefficients);
  /// offset + amplitude sin(angular_frequency t + phase).
  static MotionProfile sine(double amplitude,
                            double angular_frequency,
                            double phase = 0.0,
                            double offset = 0.0);
  /// Smooth ramp from `from` to `to`, see SmoothRamp.
  static MotionProfile smooth_ramp(double from, double to, double start, double duration);
  /// Natural cubic spline through a table; times strictly increasing, at least 2 rows.
  /// Throws InputError naming `field` otherwise.
  static MotionProfile table(std::vector<double> time,
                             std::vector<double> value,
                             const std::string& field = "table");
  /// Reads a CSV (time first, then one or more value columns; an optional header line) into a
  /// table profile of one column: the second, or the header's `column` (one file can hold a
  /// deck's heave, roll and pitch). Only a regular file of at most `max_bytes` (default 64 MB);
  /// errors name the line, never echo it.
  static MotionProfile table_from_csv(const std::string& path,
                                      std::uintmax_t max_bytes = kMaxTableBytes,
                                      const std::string& column = "");
  static constexpr std::uintmax_t kMaxTableBytes = 64u << 20;

  /// Sum of two profiles given on the same level.
  MotionProfile& add(const MotionProfile& other);
  /// Reinterprets this profile as the rate of the coordinate: value = initial + integral of it.
  MotionProfile of_rate(double initial) const;

  /// Value, rate and acceleration at time t. Allocation-free.
  ProfileSample sample(double t) const;
  /// The times an adaptive solver lands on, sorted: a smooth ramp's start, its end and the
  /// kRampParts - 1 times that divide it evenly; a table's first and last time. After a quiet
  /// stretch an implicit solver's steps are long, and with an accurate Jacobian one BDF step
  /// passed over a 0.5 s platform ramp unseen (docs/simulation.md). Inside a table the samples
  /// keep moving.
  std::vector<double> breakpoints() const;
  static constexpr int kRampParts = 8;

  const std::vector<Term>& terms() const { return terms_; }
  bool is_rate() const { return is_rate_; }
  double initial() const { return initial_; }

 private:
  std::vector<Term> terms_;
  bool is_rate_ = false;
  double initial_ = 0.0;
};

}  // namespace sepdyn
