#include "engine/gcode/post_program.h"
