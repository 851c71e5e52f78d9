// Which of the module's two images a build is, from one set of sources
// (mk/avr.mk; docs/vision_fw.md "The edges on the bus"): vision_fw (0:
// region growing and the grid) or vision_fw_edges (1: the edge clustering,
// -DVISION_FW_EDGES=1). The same bootloader, memory map and control table
// (its algorithm and threshold rows' values are the image's:
// control_table.hpp).
#pragma once
#ifndef VISION_FW_EDGES
#define VISION_FW_EDGES 0
#endif
