#include "engine/gcode/gcode_writer.h"
