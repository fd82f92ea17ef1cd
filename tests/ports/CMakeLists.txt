# firmware/ports/linux: the lockstep bus of vs-controller (label unit).
vservo_add_test(lockstep_bus_test lockstep_bus_test.cpp LABEL unit LIBS vservo::linux_port)
