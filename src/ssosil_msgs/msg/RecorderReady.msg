# Latched by the recorder on `recorder_ready` once it hears the sim's image, action and status
# topics and has recovered its output directory (partial bags of a killed recorder removed,
# every complete bag in index.csv). A collector relaunched on that directory skips the
# episodes listed here and records only the missing ones.

string out_dir
EpisodeInfo[] recorded   # env, task_id and seed of every complete bag in out_dir (from its name)
