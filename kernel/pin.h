// A pin of the package and the net on it.  The port drives it when its TRIS
// bit is 0; otherwise something outside (a test, the plant, another part)
// may drive it.  Listeners (recorders, a timer's clock input) hear every
// change of level with the cycle it happened at.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace pic18 {

class Pin {
public:
    using Listener = std::function<void(uint64_t cycle, bool level)>;

    explicit Pin(std::string name) : name_(std::move(name)) {}
    const std::string &name() const { return name_; }
    bool level() const { return level_; }

    // The MCU's own output driver.
    void drive_output(uint64_t cycle, bool enabled, bool latch);
    // An outside source; nullopt releases the line.  An undriven input
    // reads 0 (weak pull-ups are not modelled; docs/decisions.md).
    void drive_external(uint64_t cycle, std::optional<bool> level);
    // A peripheral that takes the pin over from the port (the USART's TX
    // while SPEN); nullopt hands it back.
    void drive_peripheral(uint64_t cycle, std::optional<bool> level);

    void listen(Listener l) { listeners_.push_back(std::move(l)); }

private:
    void resolve(uint64_t cycle);

    std::string name_;
    bool output_ = false;
    bool latch_ = false;
    std::optional<bool> external_;
    std::optional<bool> peripheral_;
    bool level_ = false;
    std::vector<Listener> listeners_;
};

} // namespace pic18
