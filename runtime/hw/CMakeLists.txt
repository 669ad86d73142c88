# hw: the hardware interface (a real board's driver seam) and the virtual U-ARM.
underact_layer(hw SOURCES virtual_uarm.cc LAYERS sim)
