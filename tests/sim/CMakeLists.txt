# sim tests are added here
