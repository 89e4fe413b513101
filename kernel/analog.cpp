#include "kernel/analog.h"

#include <stdexcept>

namespace pic18 {

AnalogNet::Piece AnalogNet::Wave::piece(uint64_t) const {
    throw std::logic_error("an analog wave without a closed form was asked for its pieces");
}

namespace {

class FunctionWave : public AnalogNet::Wave {
public:
    FunctionWave(AnalogNet::WaveFn wave, AnalogNet::PieceFn pieces)
        : wave_(std::move(wave)), pieces_(std::move(pieces)) {}
    double at(uint64_t cycle) const override { return wave_(cycle); }
    bool has_pieces() const override { return static_cast<bool>(pieces_); }
    AnalogNet::Piece piece(uint64_t cycle) const override { return pieces_ ? pieces_(cycle) : Wave::piece(cycle); }

private:
    AnalogNet::WaveFn wave_;
    AnalogNet::PieceFn pieces_;
};

} // namespace

void AnalogNet::drive(uint64_t cycle, WaveFn wave, double ohms, PieceFn pieces) {
    drive(cycle, Drive{0, std::make_shared<const FunctionWave>(std::move(wave), std::move(pieces)), ohms});
}

void AnalogNet::drive(uint64_t cycle, Drive d) {
    previous_ = std::move(current_);
    current_ = std::move(d);
    for (const Listener &l : listeners_)
        l(cycle);
}

} // namespace pic18
