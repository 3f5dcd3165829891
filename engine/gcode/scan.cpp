#include "engine/gcode/scan.h"
