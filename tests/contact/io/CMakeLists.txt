cstate_add_test(test_contact_io test_json.cpp LIBS cstate::contact_io)
