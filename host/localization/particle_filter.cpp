#include "particle_filter.hpp"

#include <cmath>
#include <numeric>

namespace host {
namespace localization {

using ::world::Point2;
using ::world::Pose2;

ParticleFilter::ParticleFilter(const ParticleSettings& settings, uint32_t seed)
    : settings_(settings), rng_(seed), poses_(settings.particles), weights_(settings.particles, 1.0 / settings.particles) {}

Pose2 ParticleFilter::random_pose() {
  std::uniform_real_distribution<double> x(-::world::kFieldLength / 2, ::world::kFieldLength / 2);
  std::uniform_real_distribution<double> y(-::world::kFieldWidth / 2, ::world::kFieldWidth / 2);
  std::uniform_real_distribution<double> t(-M_PI, M_PI);
  return Pose2{float(x(rng_)), float(y(rng_)), float(t(rng_))};
}

void ParticleFilter::reset(const Pose2& pose, double sigma_xy, double sigma_theta) {
  std::normal_distribution<double> nxy(0, sigma_xy), nt(0, sigma_theta);
  for (Pose2& p : poses_)
    p = Pose2{float(pose.x + nxy(rng_)), float(pose.y + nxy(rng_)), ::world::wrap_angle(float(pose.theta + nt(rng_)))};
  std::fill(weights_.begin(), weights_.end(), 1.0 / poses_.size());
}

void ParticleFilter::reset_uniform() {
  for (Pose2& p : poses_) p = random_pose();
  std::fill(weights_.begin(), weights_.end(), 1.0 / poses_.size());
}

// The sample motion model with the EKF's noise figures (pose_ekf.cpp).
void ParticleFilter::predict(const ::world::Odometry& step, const ::world::EkfNoise& noise) {
  const double walked = std::hypot(step.dx, step.dy);
  const double st = noise.odo_translation_fraction * walked + 0.002;
  const double sr = noise.odo_rotation_fraction * std::fabs(step.dtheta) + noise.odo_rotation_per_metre * walked + 0.002;
  std::normal_distribution<double> n(0, 1);
  for (Pose2& p : poses_) {
    const double dx = step.dx + st * n(rng_), dy = step.dy + st * n(rng_), dt = step.dtheta + sr * n(rng_);
    const double c = std::cos(p.theta), s = std::sin(p.theta);
    p.x = float(p.x + dx * c - dy * s);
    p.y = float(p.y + dx * s + dy * c);
    p.theta = ::world::wrap_angle(float(p.theta + dt));
  }
}

void ParticleFilter::weigh(double likelihood(const Pose2&, const void*), const void* context) {
  double sum = 0, likelihood_sum = 0;
  for (size_t i = 0; i < poses_.size(); ++i) {
    const double l = settings_.outlier_floor + likelihood(poses_[i], context);
    likelihood_sum += weights_[i] * l;
    weights_[i] *= l;
    sum += weights_[i];
  }
  for (double& w : weights_) w /= sum;
  frame_likelihood_sum_ += likelihood_sum;
  ++frame_measurements_;
}

namespace {
struct BearingContext {
  Point2 landmark;
  double bearing, sigma;
};
struct LineContext {
  Point2 foot;
  double sigma;
};
}  // namespace

void ParticleFilter::update_bearing(const Point2& landmark, double bearing, double sigma) {
  const BearingContext context{landmark, bearing, sigma};
  weigh(
      [](const Pose2& p, const void* c) {
        const BearingContext& b = *static_cast<const BearingContext*>(c);
        const double e = ::world::wrap_angle(float(b.bearing - ::world::expected_bearing(p, b.landmark)));
        return std::exp(-0.5 * e * e / (b.sigma * b.sigma));
      },
      &context);
}

// The best-fitting field line explains the foot (the EKF's association).
void ParticleFilter::update_line(const Point2& foot, double sigma) {
  const LineContext context{foot, sigma};
  weigh(
      [](const Pose2& p, const void* c) {
        const LineContext& l = *static_cast<const LineContext*>(c);
        double best = 0;
        for (uint8_t i = 0; i < ::world::kFieldLineCount; ++i) {
          Point2 expected;
          if (!::world::expected_line_foot(p, ::world::field_line(i), expected)) continue;
          const double ex = l.foot.x - expected.x, ey = l.foot.y - expected.y;
          best = std::max(best, std::exp(-0.5 * (ex * ex + ey * ey) / (l.sigma * l.sigma)));
        }
        return best;
      },
      &context);
}

double ParticleFilter::effective_sample_size() const {
  double sq = 0;
  for (double w : weights_) sq += w * w;
  return 1.0 / sq;
}

// Low-variance resampling (table 4.4) with augmented MCL's injection.
void ParticleFilter::resample_if_needed() {
  if (frame_measurements_ > 0) {
    const double w_avg = frame_likelihood_sum_ / frame_measurements_;
    w_slow_ += settings_.alpha_slow * (w_avg - w_slow_);
    w_fast_ += settings_.alpha_fast * (w_avg - w_fast_);
  }
  frame_likelihood_sum_ = 0;
  frame_measurements_ = 0;
  if (effective_sample_size() > 0.5 * poses_.size()) return;
  const double inject = w_slow_ > 0 ? std::max(0.0, 1.0 - w_fast_ / w_slow_) : 0.0;
  const size_t n = poses_.size();
  std::vector<Pose2> next(n);
  std::uniform_real_distribution<double> u(0, 1.0 / n), coin(0, 1);
  double r = u(rng_), c = weights_[0];
  size_t i = 0;
  for (size_t m = 0; m < n; ++m) {
    const double target = r + double(m) / n;
    while (target > c && i + 1 < n) c += weights_[++i];
    next[m] = coin(rng_) < inject ? random_pose() : poses_[i];
  }
  poses_.swap(next);
  std::fill(weights_.begin(), weights_.end(), 1.0 / n);
}

Pose2 ParticleFilter::estimate() const {
  double x = 0, y = 0, c = 0, s = 0;
  for (size_t i = 0; i < poses_.size(); ++i) {
    x += weights_[i] * poses_[i].x;
    y += weights_[i] * poses_[i].y;
    c += weights_[i] * std::cos(poses_[i].theta);
    s += weights_[i] * std::sin(poses_[i].theta);
  }
  return Pose2{float(x), float(y), float(std::atan2(s, c))};
}

}  // namespace localization
}  // namespace host
