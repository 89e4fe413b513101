// An analog RC servo (NE544 / M51660L-type controller) on a PWM pin.
// Each pulse's width sets the commanded angle; at its falling edge the
// controller compares it with the shaft (the potentiometer's one-shot) and,
// outside the dead band, drives the motor at full voltage for a stretched
// time proportional to the error (a P controller saturating at a whole
// frame), then brakes until the next pulse.  No pulses: no drive, so a
// loaded servo creeps.  The motor and gearbox, seen at the output shaft,
// have a linear torque-speed curve: J w' = Tstall (u - w / w0) - Tload.
// With u and Tload constant between events that is integrated exactly
// (docs/decisions.md, Servo plant).  The output line is the pot voltage,
// raised by the drive current while the motor is driven; it is put on its
// net with its closed form, piece by piece, for the A/D to follow exactly.
#pragma once

#include "kernel/analog.h"
#include "kernel/pin.h"
#include "plant/servo_spec.h"

#include <Eigen/Dense>

#include <cstdint>

namespace pic18 {

class Servo {
public:
    // `tcy_ps` is the instruction cycle the pin's cycles count; the shaft
    // starts at rest at `initial_deg`.
    Servo(const ServoSpec &spec, uint64_t tcy_ps, Pin &pwm, AnalogNet &out, double initial_deg = 0);

    // The load torque on the output shaft from `cycle` on (N m, opposing
    // positive rotation), e.g. gravity through a leg.  Edges and loads must
    // come in time order (std::logic_error otherwise): the state moves forward.
    void set_load(uint64_t cycle, double newton_metres);

    double angle_deg(uint64_t cycle) const;
    double speed_deg_s(uint64_t cycle) const;
    double current_amps(uint64_t cycle) const;
    double line_volts(uint64_t cycle) const;
    double commanded_deg() const { return commanded_deg_; }
    double stall_newton_metres() const { return t_stall_; }
    double no_load_rad_s() const { return w0_; }

private:
    // From `start` on: drive u (-1, 0, +1) until `drive_end`, braking after.
    struct Segment {
        uint64_t start = 0, drive_end = 0;
        Eigen::Vector2d x{0, 0};     // shaft angle (rad), speed (rad/s) at start
        Eigen::Vector2d x_end{0, 0}; // at drive_end, where braking starts
        double u = 0, load = 0;
        // The first cycle at which u - w/w0 has the sign of its steady value
        // (the supply current's kink): start if it has it from the start.
        uint64_t kink = 0;
        double sign_to_kink = 0, sign_from_kink = 0; // the supply current's, 0 without drive
    };

    // A segment's line on the net, kept by the drives that carry it.
    class Line : public AnalogNet::Wave {
    public:
        Line(const Servo &servo, const Segment &s) : servo_(servo), s_(s) {}
        double at(uint64_t cycle) const override;
        bool has_pieces() const override { return true; }
        AnalogNet::Piece piece(uint64_t cycle) const override;

    private:
        const Servo &servo_;
        Segment s_;
    };

    void on_edge(uint64_t cycle, bool level);
    void on_pulse(uint64_t cycle, double width_us);
    void begin(uint64_t cycle, double u, uint64_t drive_end, double load);
    Eigen::Vector2d evolve(const Eigen::Vector2d &x, double u, double load, double seconds) const;
    Eigen::Vector2d state(const Segment &s, uint64_t cycle) const;
    double current(const Segment &s, uint64_t cycle, const Eigen::Vector2d &x) const;
    double volts(const Segment &s, uint64_t cycle) const;
    void split_current(Segment &s) const;
    AnalogNet::Piece piece(const Segment &s, uint64_t cycle) const;
    AnalogNet::Piece phase_piece(uint64_t origin, const Eigen::Vector2d &x, double u, double load, double sign) const;
    double seconds(uint64_t cycles) const { return static_cast<double>(cycles) * tcy_s_; }

    ServoSpec spec_;
    double tcy_s_;
    double w0_, t_stall_, tau_m_;
    double volts_per_rad_, tau_m_cycles_;
    AnalogNet &out_;
    Segment seg_;
    uint64_t rise_ = 0;
    bool high_ = false;
    double commanded_deg_ = 0;
};

} // namespace pic18
