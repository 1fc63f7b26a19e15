ppc_add_test(NAME train/proposal_sampler_test SRCS proposal_sampler_test.cc LINK_LIBS ppc_train_lib)
ppc_add_test(NAME train/pipeline_test SRCS pipeline_test.cc LINK_LIBS ppc_train_lib ppc_test_frames nlohmann_json::nlohmann_json)
ppc_add_test(NAME train/pool_test SRCS pool_test.cc LINK_LIBS ppc_train_lib ppc_objects)
ppc_add_test(NAME train/distributed_test SRCS distributed_test.cc LINK_LIBS ppc_train_lib)
add_dependencies(train_pipeline_test ppc_train)  # TrainPipeline.TwoProcessesTrainAsOne runs the executable
