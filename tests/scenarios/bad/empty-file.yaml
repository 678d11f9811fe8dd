# a file holding nothing but this comment | expect: the scenario is empty
