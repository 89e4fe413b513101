// An analog net: the analog side of an AN pin, or the output of an external
// analog part.  What drives it is a voltage behind a source resistance, from
// a cycle on: piecewise constant (drive(cycle, volts, ohms)) or a function of
// the cycle (drive(cycle, wave, ohms)), optionally with its closed form piece
// by piece, which lets a listener integrate it exactly instead of sampling
// it.  An undriven net is open (infinite resistance): a hold capacitor on it
// keeps its charge.  Listeners hear each change with its cycle after it took
// effect; the drive in force before it is still available as previous(), so
// a listener can integrate up to the change.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace pic18 {

class AnalogNet {
public:
    // The wave from a cycle until `until` (exclusive), in time between whole
    // cycles too: v = a + b s + k e^(-s / lambda), s the cycles since `origin`
    // (k = 0: a ramp).  At whole cycles it is the wave, to rounding.
    struct Piece {
        uint64_t origin, until;
        double a, b, k, lambda;
    };
    // A voltage that is a function of the cycle, optionally with its closed
    // form piece by piece.  Immutable, so that the drives carrying it (a
    // net's current and previous one, a multiplexer's output) share it.
    class Wave {
    public:
        virtual ~Wave() = default;
        virtual double at(uint64_t cycle) const = 0;
        virtual bool has_pieces() const { return false; }
        // The piece holding at `cycle`; only where has_pieces().
        virtual Piece piece(uint64_t cycle) const;
    };
    using WaveFn = std::function<double(uint64_t cycle)>;
    using PieceFn = std::function<Piece(uint64_t cycle)>;
    using Listener = std::function<void(uint64_t cycle)>;
    static constexpr double kOpen = std::numeric_limits<double>::infinity();

    struct Drive {
        double volts = 0;
        std::shared_ptr<const Wave> wave; // set: the voltage is wave->at(cycle) instead of volts
        double ohms = kOpen;              // source resistance
        double at(uint64_t cycle) const { return wave ? wave->at(cycle) : volts; }
        bool has_pieces() const { return wave && wave->has_pieces(); }
        bool open() const { return ohms == kOpen; }
    };

    explicit AnalogNet(std::string name) : name_(std::move(name)) {}
    const std::string &name() const { return name_; }

    void drive(uint64_t cycle, double volts, double ohms) { drive(cycle, Drive{volts, nullptr, ohms}); }
    void drive(uint64_t cycle, std::shared_ptr<const Wave> wave, double ohms) {
        drive(cycle, Drive{0, std::move(wave), ohms});
    }
    // A wave from functions, `pieces` optional.
    void drive(uint64_t cycle, WaveFn wave, double ohms, PieceFn pieces = nullptr);
    void drive(uint64_t cycle, Drive d);
    void release(uint64_t cycle) { drive(cycle, Drive{}); }

    const Drive &current() const { return current_; }
    const Drive &previous() const { return previous_; }
    double voltage(uint64_t cycle) const { return current_.at(cycle); }
    double resistance() const { return current_.ohms; }

    void listen(Listener l) { listeners_.push_back(std::move(l)); }

private:
    std::string name_;
    Drive current_, previous_;
    std::vector<Listener> listeners_;
};

} // namespace pic18
