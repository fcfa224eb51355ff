#pragma once

// The jog panel on its controller on a simulated bench with a virtual clock, shown, as
// the jog tests drive it.
#include "app/cli/bench_options.h"
#include "app/composition_root.h"
#include "hal/api/bench.h"
#include "ui/jog/jog_controller.h"
#include "ui/jog/jog_panel.h"
#include "ui/log/event_log.h"

#include <memory>

struct JogRig {
    starbench::hal::Bench bench;
    std::unique_ptr<starbench::ui::EventLog> log = std::make_unique<starbench::ui::EventLog>();
    std::unique_ptr<starbench::ui::JogController> jog;
    std::unique_ptr<starbench::ui::JogPanel> panel;

    explicit JogRig(unsigned seed) : bench(benchOf(seed))
    {
        jog = std::make_unique<starbench::ui::JogController>(*bench.turntable, bench.star_sensor->info(), *log);
        panel = std::make_unique<starbench::ui::JogPanel>(*jog);
        panel->show();
    }
    ~JogRig()
    {
        panel.reset();  // the widgets before the controller they show
        jog.reset();
    }
    JogRig(const JogRig &) = delete;
    JogRig &operator=(const JogRig &) = delete;

private:
    static starbench::hal::Bench benchOf(unsigned seed)
    {
        starbench::app::BenchChoice choice;
        choice.seed = seed;
        choice.clock = starbench::app::BenchClock::Virtual;
        return starbench::app::makeBench(choice);
    }
};
