robot name = arm { link base }
