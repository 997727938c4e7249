// session.hpp -- the state LinuxCNC's interpreter (librs274) shares with its host program through
// the canonical machining functions (canon.cpp): the world model it asks about and the motions
// and machine commands it produces. One session at a time (librs274 calls free functions).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "decas/import/linuxcnc.hpp"

class InterpBase;

namespace decas::import::linuxcnc_detail {

struct Session {
    InterpBase* interp = nullptr;  // for the line and file of non-motion calls
    std::string parameter_file;    // in the session's temporary folder

    // World model, as LinuxCNC's canon keeps it: the current point in machine coordinates and
    // the offsets, all in mm (X Y Z A B C U V W; converted from the program's units when they
    // are set), the XY rotation in degrees.
    std::array<double, 9> machine{};
    std::array<double, 9> g5x{}, g92{}, tool{};
    double xy_rotation = 0;
    int units = 2;            // CANON_UNITS: 1 inches, 2 mm, 3 cm
    int plane = 1;            // CANON_PLANE: 1 XY, 2 YZ, 3 XZ
    double feed_rate = 0;     // program units per minute
    bool feed_set = false;
    double traverse_rate = 0;
    int motion_mode = 1;
    double motion_tolerance = 0, naivecam_tolerance = 0;
    int feed_mode = 0;
    double spindle_speed = 0;
    int spindle_direction = 1;  // CANON_DIRECTION
    bool flood = false, mist = false;
    bool block_delete = false, optional_stop = false;
    int selected_pocket = -1, loaded_pocket = 0;
    std::array<double, 9> probe{};
    bool other_axes_moved = false;

    // What the program did: motions in mm, machine coordinates, and the other calls.
    std::vector<CanonicalMove> moves;
    std::vector<MachineEvent> events;
    std::string canon_error;  // the last CANON_ERROR text

    double mm_per_unit() const { return units == 1 ? 25.4 : units == 3 ? 10.0 : 1.0; }
    // Program coordinates (program units) to machine coordinates in mm: G92, then the XY
    // rotation, then G5x and the tool offset (LinuxCNC's order); and back.
    std::array<double, 9> to_machine(const std::array<double, 9>& program) const;
    std::array<double, 9> to_program(const std::array<double, 9>& machine) const;
    void event(const std::string& text);
};

// The session the canonical functions work on (null outside an interpretation).
Session*& active_session();

}  // namespace decas::import::linuxcnc_detail
