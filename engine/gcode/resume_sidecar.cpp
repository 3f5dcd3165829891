#include "engine/gcode/resume_sidecar.h"
