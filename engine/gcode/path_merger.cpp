#include "engine/gcode/path_merger.h"
