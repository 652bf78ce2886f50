cstate_add_test(test_contact_model test_principal_contact.cpp LIBS cstate::contact)
cstate_add_test(test_contact_detect test_detect.cpp LIBS cstate::contact)
cstate_add_test(test_contact_constraints test_constraints.cpp LIBS cstate::contact)
cstate_add_test(test_contact_neighbours test_neighbours.cpp LIBS cstate::contact)
