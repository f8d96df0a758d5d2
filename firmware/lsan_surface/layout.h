// The surface this firmware drives: the paper's prototype, a T of 4 cells on 10 Firgelli
// L12-I actuators (paper, "Experimental Prototype"). Actuator order and cell corners are
// those of lsan_mj.layout.Layout.prototype() (actuators column-major by (I, J); corners
// P1..P4 = SW, SE, NE, NW), so the host can check them against its scenario (INFO).
// tests/test_hw_firmware.py holds this table to the Python layout.
#pragma once
#include <stdint.h>

namespace lsan {

const uint8_t N_ACTUATORS = 10;
const uint8_t N_CELLS = 4;
// Corner actuators P1..P4 of each cell, as indices into the actuator order.
const uint8_t CELLS[N_CELLS][4] = {
    {0, 3, 4, 1},  // C[1,2]
    {2, 5, 6, 3},  // C[2,1]
    {3, 6, 7, 4},  // C[2,2]
    {6, 8, 9, 7},  // C[3,2]
};
const uint32_t STROKE_UM = 100000;   // um, Firgelli L12-I 100 mm stroke (paper)
const uint32_t SPEED_UM_S = 23000;   // um/s, Firgelli L12-I 23 mm/s (paper)
const uint16_t PLANARITY_TOL_UM = 20;  // um, as lsan_mj.hw.device.PLANARITY_TOL_UM
const uint16_t WATCHDOG_MS = 1000;   // ms of host silence before the surface is levelled
const uint8_t N_OBJECTS = 0;         // this board has no camera

}  // namespace lsan
