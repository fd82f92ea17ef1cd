vservo_add_test(arm_node_test arm_node_test.cpp LABEL unit LIBS vservo::arm_node vservo::app)
