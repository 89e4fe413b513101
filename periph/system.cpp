#include "system.h"

#include <algorithm>

namespace pic18 {

Mcu &System::add(McuConfig config, std::shared_ptr<const FirmwareImage> firmware) {
    if (!mcus_.empty() && config.fosc_hz != mcus_.front()->config().fosc_hz)
        throw SimError("all MCUs of one system run at the same Fosc");
    mcus_.push_back(std::make_unique<Mcu>(std::move(config), std::move(firmware)));
    return *mcus_.back();
}

void System::run_until(uint64_t cycle) {
    while (now_ < cycle) {
        uint64_t end = std::min(cycle, now_ + window_);
        for (auto &m : mcus_)
            m->run_until(end);
        now_ = end;
    }
}

} // namespace pic18
