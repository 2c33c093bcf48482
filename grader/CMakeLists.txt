# grader (engine to come)
