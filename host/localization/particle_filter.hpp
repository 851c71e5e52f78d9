// The Linux-class configuration's self-localisation (thesis 4.1.3, 4.2.1:
// the 2009 robots moved it to the main CPU; the ATmega128's 4 KB "was
// obviously too small for some available techniques in robotics such as
// particle filtering"): Monte Carlo localisation with the same inputs and
// measurement models as the CM5's EKF (cm5_os/world/pose_ekf), so the two
// can be compared on the same runs (localization_run.hpp).
//
// Augmented MCL (Thrun, Burgard, Fox, Probabilistic Robotics, table 8.3):
// the sample motion model per particle, weights from Gaussian likelihoods
// with a floor for outliers, low-variance resampling when the effective
// sample size falls under half, and random particles injected while the
// short-term average likelihood is below the long-term one (kidnapping).
#pragma once
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>
#include "cm5_os/world/pose_ekf.hpp"

namespace host {
namespace localization {

struct ParticleSettings {
  size_t particles = 500;
  double alpha_slow = 0.01, alpha_fast = 0.2;  // table 8.3's averaging rates
  double outlier_floor = 0.05;  // likelihood of a measurement no model explains
};

class ParticleFilter {
 public:
  ParticleFilter(const ParticleSettings& settings, uint32_t seed);

  void reset(const ::world::Pose2& pose, double sigma_xy, double sigma_theta);
  void reset_uniform();  // anywhere on the field, any heading
  void predict(const ::world::Odometry& step, const ::world::EkfNoise& noise);
  void update_bearing(const ::world::Point2& landmark, double bearing, double sigma);
  void update_line(const ::world::Point2& foot, double sigma);
  // Resamples when the weights have degenerated (and injects random
  // particles as augmented MCL asks); call after a frame's updates.
  void resample_if_needed();

  ::world::Pose2 estimate() const;  // weighted mean, circular mean of the heading
  size_t size() const { return poses_.size(); }
  double effective_sample_size() const;

 private:
  void weigh(double likelihood_of_particle(const ::world::Pose2&, const void*), const void* context);
  ::world::Pose2 random_pose();

  ParticleSettings settings_;
  std::mt19937 rng_;
  std::vector<::world::Pose2> poses_;
  std::vector<double> weights_;
  double w_slow_ = 0, w_fast_ = 0;
  double frame_likelihood_sum_ = 0;
  int frame_measurements_ = 0;
};

}  // namespace localization
}  // namespace host
