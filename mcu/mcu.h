// One PIC18F258: its core, SFR bus, interrupt controller, ports, timers, A/D,
// USART and CAN module, and the firmware instance running on its own fiber.
#pragma once

#include "isa/cpu.h"
#include "kernel/core.h"
#include "kernel/fiber.h"
#include "kernel/firmware.h"
#include "kernel/sfr_bus.h"
#include "periph/adc.h"
#include "periph/can_module.h"
#include "periph/interrupts.h"
#include "periph/ports.h"
#include "periph/timer0.h"
#include "periph/timer1.h"
#include "periph/timer2.h"
#include "periph/usart.h"

#include <memory>
#include <optional>
#include <string>

namespace pic18 {

class SimError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The firmware did something the part cannot survive or the simulator cannot
// model: a bad access, a division by zero, a stack overflow, an interrupt
// with no ISR.  The MCU stops at `cycle`; the others can still report.
class FirmwareFault : public SimError {
public:
    FirmwareFault(std::string mcu_, uint64_t cycle_, std::string what_)
        : SimError(mcu_ + ": firmware fault at cycle " + std::to_string(cycle_) + ": " + what_), mcu(std::move(mcu_)),
          cycle(cycle_), what_happened(std::move(what_)) {}
    std::string mcu;
    uint64_t cycle;
    std::string what_happened;
};

struct McuConfig {
    std::string name = "mcu0";
    double fosc_hz = 40e6; // 10 MHz crystal, HS-PLL
    bool spin_fast_forward = true;
    // The host stack the firmware (and the simulator code it calls) runs
    // on; host frames are far larger than the PIC18's 31-level stack.
    std::size_t stack_bytes = Fiber::kDefaultStackBytes;
};

class Mcu {
public:
    // Without firmware the MCU only runs its peripherals (register-level tests).
    Mcu(McuConfig config, std::shared_ptr<const FirmwareImage> firmware = nullptr);
    // A real .hex program on the instruction-set core (isa/), on the same peripherals.
    Mcu(McuConfig config, std::shared_ptr<const isa::Program> program);
    ~Mcu();

    const McuConfig &config() const { return config_; }
    const std::string &name() const { return config_.name; }
    uint64_t tcy_ps() const { return tcy_ps_; }
    uint64_t now() const { return core_.now(); }

    // Run firmware and peripherals up to `cycle`.  Throws FirmwareFault when
    // the firmware faulted, then and on every later call.
    void run_until(uint64_t cycle);
    // The fault that stopped this MCU, if one did.
    const FirmwareFault *fault() const { return fault_report_ ? &*fault_report_ : nullptr; }
    bool main_returned() const { return main_returned_; }
    uint64_t main_returned_at() const { return main_returned_at_; }
    uint64_t spin_skipped_cycles() const { return spin_skipped_; }
    // Switches to the firmware's fiber so far (the benchmark's counter).
    uint64_t fiber_resumes() const { return fiber_resumes_; }
    // Windows a spin loop spent parked, its fiber not resumed (decisions J3).
    uint64_t parked_windows() const { return parked_windows_; }

    Core &core() { return core_; }
    SfrBus &bus() { return bus_; }
    InterruptController &irq() { return irq_; }
    Ports &ports() { return ports_; }
    Pin &pin(const std::string &name) { return ports_.pin(name); }
    Timer0 &timer0() { return timer0_; }
    Timer1 &timer1() { return timer1_; }
    Timer2 &timer2() { return timer2_; }
    Adc &adc() { return adc_; }
    // The analog side of AN0..AN4 (RA0-RA3, RA5).
    AnalogNet &an(int channel) { return adc_.an(channel); }
    Usart &usart() { return usart_; }
    // The CAN module; CANTX/CANRX are RB2/RB3, the bus is a can::Bus (System::enable_can).
    CanModule &can() { return can_; }
    const FirmwareInstance *firmware() const { return firmware_.get(); }
    // The instruction-set core running a .hex program, or null.
    isa::Cpu *cpu() { return cpu_.get(); }

private:
    static uint8_t rt_read(void *ctx, uint16_t addr);
    static void rt_write(void *ctx, uint16_t addr, uint8_t value);
    static void rt_sync(void *ctx);
    static void rt_spin(void *ctx, const pic18_spin_loop *loop);
    void fast_forward(const pic18_spin_loop *loop);
    bool spin_repeats(const pic18_spin_loop *loop, uint64_t now, uint64_t horizon);
    void skipped(const pic18_spin_loop *loop, uint64_t cycles);
    bool park(uint64_t end);
    [[noreturn]] static void rt_fault(void *ctx, const char *message);
    [[noreturn]] static void isa_fault(void *ctx, const std::string &message);
    void fiber_body();
    void check_fault();
    std::string describe(const FiberFault &f) const;

    McuConfig config_;
    uint64_t tcy_ps_;
    std::unique_ptr<FirmwareInstance> firmware_;
    pic18_clock own_clock_{0, 0};
    pic18_rt rt_{};
    Core core_;
    // What a window reads besides the core, beside it: an MCU's window
    // touches few cache lines, and a window visits every MCU.
    uint64_t spin_skipped_ = 0;
    uint64_t fiber_resumes_ = 0;
    // The last spin-loop check: which loop, at what cycle, under what horizon.
    const pic18_spin_loop *spin_loop_ = nullptr;
    uint64_t spin_at_ = 0, spin_horizon_ = 0;
    // A loop that may be parked: skipped to the horizon, its header's check
    // (its only one) due next at park_at_; cleared when the firmware goes on.
    const pic18_spin_loop *park_loop_ = nullptr;
    uint64_t park_at_ = 0;
    uint64_t parked_windows_ = 0;
    SfrBus bus_;
    InterruptController irq_;
    Ports ports_;
    Timer0 timer0_;
    Timer1 timer1_;
    Timer2 timer2_;
    Adc adc_;
    Usart usart_;
    CanModule can_;
    std::unique_ptr<isa::Cpu> cpu_;
    std::unique_ptr<Fiber> fiber_;
    std::string fault_;
    std::optional<FirmwareFault> fault_report_;
    bool main_returned_ = false;
    uint64_t main_returned_at_ = 0;
};

} // namespace pic18
