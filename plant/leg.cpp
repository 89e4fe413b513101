#include "plant/leg.h"

#include <algorithm>
#include <cmath>

namespace pic18 {

namespace {

constexpr double kG = 9.80665; // standard gravity, m/s^2
constexpr double kPi = 3.14159265358979323846;

// A link at `phi` from hanging straight down points along (sin, -cos) phi;
// this is that direction's derivative with respect to phi.
Eigen::Vector2d d_down(double phi) { return {std::cos(phi), std::sin(phi)}; }

} // namespace

Leg::Leg(const LegSpec &spec, uint64_t tcy_ps, Servo &hip, Servo &knee)
    : spec_(spec), step_(static_cast<uint64_t>(std::llround(spec.step_s / (static_cast<double>(tcy_ps) * 1e-12)))),
      hip_(hip), knee_(knee) {
    load_servos(0);
    set_foot_forces(0, {0, 0, 0, 0});
}

// tau = sum over links of Jc^T (0, -m g), Jc the Jacobian of the link's
// centre of mass: link 1 at angle q1, link 2 at q1 + q2.
Eigen::Vector2d Leg::gravity_torques(const LegSpec &spec, const Eigen::Vector2d &q) {
    const LinkSpec &l1 = spec.links[0], &l2 = spec.links[1];
    double p1 = q(0), p2 = q(0) + q(1);
    Eigen::Matrix2d j1, j2; // columns: d(com)/dq1, d(com)/dq2
    j1 << l1.com_m * d_down(p1), Eigen::Vector2d::Zero();
    j2 << l1.length_m * d_down(p1) + l2.com_m * d_down(p2), l2.com_m * d_down(p2);
    Eigen::Vector2d weight1{0, -l1.mass_kg * kG}, weight2{0, -l2.mass_kg * kG};
    return j1.transpose() * weight1 + j2.transpose() * weight2;
}

void Leg::advance_to(uint64_t cycle) {
    while (last_ + step_ <= cycle)
        load_servos(last_ + step_);
}

// Gravity helping a joint's positive rotation is a negative load.
void Leg::load_servos(uint64_t cycle) {
    last_ = cycle;
    Eigen::Vector2d q{hip_.angle_deg(cycle) * kPi / 180, knee_.angle_deg(cycle) * kPi / 180};
    Eigen::Vector2d tau = gravity_torques(spec_, q);
    hip_.set_load(cycle, -tau(0));
    knee_.set_load(cycle, -tau(1));
}

void Leg::set_foot_forces(uint64_t cycle, const std::array<double, kSensors> &newtons) {
    for (int i = 0; i < kSensors; ++i) {
        double v =
            std::clamp(newtons[static_cast<std::size_t>(i)] * spec_.sensor_volts_per_newton, 0.0, spec_.supply_volts);
        sensor(i).drive(cycle, v, spec_.sensor_ohms);
    }
}

std::optional<Eigen::Vector2d> Leg::centre_of_pressure_mm(uint64_t cycle) const {
    Eigen::Vector2d moment = Eigen::Vector2d::Zero();
    double total = 0;
    for (int i = 0; i < kSensors; ++i) {
        double f = sensors_[static_cast<std::size_t>(i)].voltage(cycle) / spec_.sensor_volts_per_newton;
        moment += f * spec_.sensors_mm[static_cast<std::size_t>(i)];
        total += f;
    }
    if (total <= 0)
        return std::nullopt;
    return moment / total;
}

} // namespace pic18
