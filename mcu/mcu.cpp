#include "mcu/mcu.h"
#include "kernel/host_time.h"

#include <cmath>
#include <optional>

namespace pic18 {

namespace {

pic18_clock *clock_of(FirmwareInstance *fw, pic18_clock *own) { return fw ? fw->clock() : own; }

uint64_t tcy_ps_for(double fosc_hz) {
    if (!(fosc_hz > 0) || fosc_hz > 64e6)
        throw SimError("oscillator frequency must be above 0 and at most 64 MHz");
    return static_cast<uint64_t>(std::llround(4e12 / fosc_hz));
}

std::unique_ptr<FirmwareInstance> instance_of(const std::shared_ptr<const FirmwareImage> &image) {
    return image ? std::make_unique<FirmwareInstance>(image) : nullptr;
}

} // namespace

Mcu::Mcu(McuConfig config, std::shared_ptr<const FirmwareImage> firmware)
    : config_(std::move(config)), tcy_ps_(tcy_ps_for(config_.fosc_hz)), firmware_(instance_of(firmware)),
      core_(clock_of(firmware_.get(), &own_clock_)), irq_(core_, bus_), ports_(core_, bus_),
      timer0_(core_, bus_, irq_, ports_.pin("RA4")), timer1_(core_, bus_, irq_, ports_.pin("RC0"), ports_.pin("RC1")),
      timer2_(core_, bus_, irq_), adc_(core_, bus_, irq_, ports_.port('A'), tcy_ps_),
      usart_(core_, bus_, irq_, ports_.pin("RC6"), ports_.pin("RC7")), can_(core_, bus_, irq_, tcy_ps_) {
    if (!firmware_)
        return;
    *firmware_->clock() = pic18_clock{0, 0};
    rt_ = pic18_rt{PIC18_ABI_VERSION, this, &rt_read, &rt_write, &rt_sync, &rt_spin, &rt_fault, bus_.plain_reads()};
    firmware_->install(&rt_);
    irq_.set_isr(Vector::High, firmware_->isr_high());
    irq_.set_isr(Vector::Low, firmware_->isr_low());
    fiber_ = std::make_unique<Fiber>([this] { fiber_body(); }, config_.stack_bytes);
    core_.set_window_yield([](void *self) { static_cast<Mcu *>(self)->fiber_->yield(); }, this);
}

// The .hex core takes the firmware's place: its fiber runs the CPU from the
// reset vector, the interrupt controller enters its vectors.
Mcu::Mcu(McuConfig config, std::shared_ptr<const isa::Program> program) : Mcu(std::move(config)) {
    cpu_ = std::make_unique<isa::Cpu>(std::move(program), core_, &own_clock_, bus_, irq_, tcy_ps_);
    cpu_->set_fault_handler(&isa_fault, this);
    irq_.set_isr(Vector::High, &isa::Cpu::interrupt_entry, cpu_.get());
    irq_.set_isr(Vector::Low, &isa::Cpu::interrupt_entry, cpu_.get());
    isa::Cpu *cpu = cpu_.get();
    ports_.pin("RA4").listen([cpu](uint64_t, bool) { cpu->input_in_sleep(isa::Cpu::SleepInput::T0cki); });
    ports_.pin("RC7").listen([cpu](uint64_t, bool level) {
        if (!level)
            cpu->input_in_sleep(isa::Cpu::SleepInput::RxStart);
    });
    fiber_ = std::make_unique<Fiber>([this] { cpu_->run_from_reset(); }, config_.stack_bytes);
    core_.set_window_yield([](void *self) { static_cast<Mcu *>(self)->fiber_->yield(); }, this);
}

Mcu::~Mcu() = default;

// A constant address is checked by the pass; one computed at run time
// (__pic18_sfr[i]) is checked here.
uint8_t Mcu::rt_read(void *ctx, uint16_t addr) {
    if (addr < SfrBus::kBase || addr >= PIC18_DATA_SIZE)
        rt_fault(ctx, "SFR read at a computed address outside 0xF00..0xFFF");
    return host_time::charged(host_time::Area::Peripherals, host_time::Area::Firmware,
                              [&] { return static_cast<Mcu *>(ctx)->bus_.read(addr); });
}

void Mcu::rt_write(void *ctx, uint16_t addr, uint8_t value) {
    if (addr < SfrBus::kBase || addr >= PIC18_DATA_SIZE)
        rt_fault(ctx, "SFR write at a computed address outside 0xF00..0xFFF");
    host_time::charged(host_time::Area::Peripherals, host_time::Area::Firmware,
                       [&] { static_cast<Mcu *>(ctx)->bus_.write(addr, value); });
}

void Mcu::rt_sync(void *ctx) {
    auto *m = static_cast<Mcu *>(ctx);
    host_time::charged(host_time::Area::Core, host_time::Area::Firmware, [m] { m->core_.sync(); });
    m->park_loop_ = nullptr;
}

// Whole iterations are skipped only if every SFR the loop reads keeps its
// value until the next event; then skipping is exact.  The check sits at the
// top of the loop, before its exit test, so it must also be known that an
// iteration with these values does not exit: only when the previous check
// was this loop's, one iteration ago, with no sync between (same horizon).
void Mcu::rt_spin(void *ctx, const pic18_spin_loop *loop) {
    auto *m = static_cast<Mcu *>(ctx);
    if (!m->config_.spin_fast_forward || loop->iter_cost == 0)
        return;
    host_time::charged(host_time::Area::Core, host_time::Area::Firmware, [m, loop] { m->fast_forward(loop); });
}

void Mcu::fast_forward(const pic18_spin_loop *loop) {
    if (spin_repeats(loop, core_.now(), core_.horizon()))
        skipped(loop, core_.skip_iterations(loop->iter_cost));
}

// A spin check at `now` under `horizon`: whether whole iterations may be
// skipped from it (S4, S5).
bool Mcu::spin_repeats(const pic18_spin_loop *loop, uint64_t now, uint64_t horizon) {
    bool repeated = loop == spin_loop_ && now == spin_at_ + loop->iter_cost && horizon == spin_horizon_;
    spin_loop_ = loop, spin_at_ = now, spin_horizon_ = horizon;
    if (!repeated)
        return false;
    for (uint32_t i = 0; i < loop->n_sfr_reads; ++i)
        if (!bus_.stable(loop->sfr_reads[i]))
            return false;
    return true;
}

// A loop whose header check is its only one and that reads no SFR may be
// parked once it has skipped: its next check is then the one that crosses.
void Mcu::skipped(const pic18_spin_loop *loop, uint64_t cycles) {
    spin_skipped_ += cycles;
    spin_at_ += cycles;
    if (loop->checks == 1 && loop->n_sfr_reads == 0)
        park_loop_ = loop, park_at_ = spin_at_ + loop->iter_cost;
}

// Decisions J3.  The fiber handed control back at the header check of a
// parkable loop, one iteration after skipping to the window's end; only an
// interrupt can end the loop.  Its header checks in the next window are
// replayed here instead of resuming it: its sync returns (if the check is
// before the horizon), each iteration's check is a spin check, until one
// crosses the horizon; what is due there happens, and if no interrupt then
// wants to vector, on to the next horizon, up to the window's end.  When one
// does, the fiber resumes there, in its sync, and takes it.
bool Mcu::park(uint64_t end) {
    uint64_t n = core_.now() + core_.deferred();
    if (n != park_at_)
        return false;
    core_.set_window_end(end);
    const pic18_spin_loop *loop = park_loop_;
    while (!irq_.wanted()) { // a flag raised at the last due point: the fiber takes it
        uint64_t h = core_.horizon();
        if (n < h) {
            park_loop_ = nullptr; // as when rt_sync returns
            for (n += loop->iter_cost; n < h; n += loop->iter_cost)
                if (spin_repeats(loop, n, h)) {
                    uint64_t skip = Core::whole_iterations(n, h, loop->iter_cost);
                    skipped(loop, skip);
                    n += skip;
                }
        }
        core_.pass_parked(h, n);
        if (h >= core_.window_end()) {
            ++parked_windows_;
            return true;
        }
    }
    return false;
}

void Mcu::isa_fault(void *ctx, const std::string &message) { rt_fault(ctx, message.c_str()); }

void Mcu::rt_fault(void *ctx, const char *message) {
    auto *m = static_cast<Mcu *>(ctx);
    m->fault_ = message;
    m->core_.note_fault();
    for (;;)
        m->fiber_->yield();
}

// main runs first; if it returns, the MCU idles with its peripherals and
// interrupts still running (docs/decisions.md).
void Mcu::fiber_body() {
    firmware_->main()();
    main_returned_ = true;
    main_returned_at_ = core_.now();
    pic18_clock *clock = firmware_->clock();
    for (;;) {
        clock->cycles = std::max(clock->cycles, clock->horizon);
        core_.sync();
    }
}

void Mcu::run_until(uint64_t cycle) {
    check_fault();
    if (!firmware_ && !cpu_) {
        core_.idle_until(cycle);
        check_fault();
        return;
    }
    if (core_.now() >= cycle)
        return;
    if (park_loop_ && park(cycle)) {
        check_fault();
        return;
    }
    core_.set_window_end(cycle);
    ++fiber_resumes_;
    // The fiber resumes where it yielded, in the core's sync.
    host_time::Scope core(host_time::Area::Core);
    try {
        fiber_->resume();
    } catch (const FiberFault &f) {
        fault_ = describe(f);
        core_.note_fault();
    }
    check_fault();
}

// What a signal on the firmware's fiber means, in the firmware's terms.
std::string Mcu::describe(const FiberFault &f) const {
    std::string what = f.what();
    if (f.stack_overflow)
        what = "stack overflow: the firmware used all of its " + std::to_string(fiber_->stack_bytes() / 1024) +
               " KiB host stack (unbounded recursion?)";
    else if (!firmware_)
        return what;
    else if (firmware_->in_runtime_area(f.address))
        what = "the firmware wrote over the simulator's runtime data (an array overrun?)";
    std::optional<std::string> fn = firmware_->function_at(f.pc);
    if (!fn)
        return what;
    if (*fn == "__pic18_main")
        return what + " (in main)";
    if (*fn == "__pic18_isr_high" || *fn == "__pic18_isr_low")
        return what + " (in the " + (*fn == "__pic18_isr_high" ? "high" : "low") + "-priority interrupt routine)";
    return what + " (in " + *fn + ")";
}

void Mcu::check_fault() {
    if (!core_.faulted()) [[likely]]
        return;
    if (fault_.empty() && !irq_.fault().empty())
        fault_ = irq_.fault();
    if (fault_.empty() && !usart_.fault().empty())
        fault_ = usart_.fault();
    if (fault_.empty() && !can_.fault().empty())
        fault_ = can_.fault();
    if (!fault_.empty() && !fault_report_)
        fault_report_.emplace(config_.name, core_.now(), fault_);
    if (fault_report_)
        throw *fault_report_;
}

} // namespace pic18
