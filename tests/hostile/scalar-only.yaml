agebot
