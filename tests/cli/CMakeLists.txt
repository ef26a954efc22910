# The command-line tool on the bundled data: the exit code and the lines a user reads.
if(TARGET aatsipp)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/prioritized)
  # The authors' example planned as AA-SIPP-m plans it; then one agent's file checked against
  # the obstacles and every other agent.
  add_test(NAME cli_prioritized_plans_the_authors_example
    COMMAND aatsipp prioritized ${OMPL_AATSIPP_DATA_DIR}/aa-sipp-m/all_in_one_example.xml --log ${out}/log.xml --output ${out})
  set_tests_properties(cli_prioritized_plans_the_authors_example PROPERTIES LABELS cli FIXTURES_SETUP prioritized_out
    PASS_REGULAR_EXPRESSION "7 of 7 agents planned in [0-9.]+ s \\(1 order, 0 searched again\\); sum of arrivals [0-9.]+ s.*wrote 7 agent scenarios.*wrote [^\n]*log.xml")
  add_test(NAME cli_prioritized_agent_plan_verifies
    COMMAND aatsipp verify ${out}/agent_004.json --plan ${out}/agent_004.plan.json)
  set_tests_properties(cli_prioritized_agent_plan_verifies PROPERTIES LABELS cli FIXTURES_REQUIRED prioritized_out
    PASS_REGULAR_EXPRESSION "verified: +valid")
  # The split files of the same example, with options that override the instance's.
  add_test(NAME cli_prioritized_split_instance_and_overrides
    COMMAND aatsipp prioritized --map ${OMPL_AATSIPP_DATA_DIR}/aa-sipp-m/map_example.xml
      --task ${OMPL_AATSIPP_DATA_DIR}/aa-sipp-m/task_example.xml --config ${OMPL_AATSIPP_DATA_DIR}/aa-sipp-m/config_example.xml
      --obstacles ${OMPL_AATSIPP_DATA_DIR}/aa-sipp-m/obstacles_example.xml --order longest_first --rescheduling rules
      --time-limit inf --concurrent-robots 2 --robots-ahead 3)
  set_tests_properties(cli_prioritized_split_instance_and_overrides PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "7 of 7 agents planned")
  # A scenario file is not a multi-agent instance: refused by name.
  add_test(NAME cli_prioritized_refuses_a_scenario_file
    COMMAND aatsipp prioritized ${OMPL_AATSIPP_DATA_DIR}/warehouse-demo.json)
  set_tests_properties(cli_prioritized_refuses_a_scenario_file PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "aatsipp: error: prioritized planning reads AA-SIPP-m instances \\(.xml\\), got [^\n]*warehouse-demo.json")
  # Every --time-limit: any positive number of seconds up to inf holds as given (1e10 s is
  # past what OMPL's clock arithmetic adds without overflow); zero, negative and NaN are
  # refused by every subcommand with the same message.
  foreach(limit 1e10 1e18 inf)
    string(MAKE_C_IDENTIFIER "${limit}" name)
    add_test(NAME cli_plan_solves_under_time_limit_${name}
      COMMAND aatsipp plan ${OMPL_AATSIPP_DATA_DIR}/warehouse-demo.json --time-limit ${limit})
    set_tests_properties(cli_plan_solves_under_time_limit_${name} PROPERTIES LABELS cli
      PASS_REGULAR_EXPRESSION "status: +Exact solution")
  endforeach()
  foreach(limit 0 -1 nan)
    string(MAKE_C_IDENTIFIER "${limit}" name)
    foreach(command "plan;${OMPL_AATSIPP_DATA_DIR}/warehouse-demo.json"
                    "run;${OMPL_AATSIPP_DATA_DIR}/warehouse-demo.json"
                    "render;${OMPL_AATSIPP_DATA_DIR}/warehouse-demo.json;--output;${CMAKE_CURRENT_BINARY_DIR}/refused"
                    "prioritized;${OMPL_AATSIPP_DATA_DIR}/aa-sipp-m/all_in_one_example.xml"
                    "generate;--map;${OMPL_AATSIPP_DATA_DIR}/warehouse-70x46.xml;--output;${CMAKE_CURRENT_BINARY_DIR}/refused")
      list(GET command 0 sub)
      add_test(NAME cli_${sub}_refuses_time_limit_${name} COMMAND aatsipp ${command} --time-limit ${limit})
      set_tests_properties(cli_${sub}_refuses_time_limit_${name} PROPERTIES LABELS cli
        PASS_REGULAR_EXPRESSION "--time-limit: ${limit} is not a positive number of seconds \\(inf for no limit\\)")
    endforeach()
  endforeach()
  # A ROS map_server map as the split instance's --map: the warehouse at 0.5 m per pixel plans
  # agent 0 as the AA-SIPP-m map does; a rotated map is refused with its file, line and key.
  set(rosmap ${PROJECT_SOURCE_DIR}/tests/io/rosmap/warehouse.yaml)
  add_test(NAME cli_plan_takes_a_ros_map
    COMMAND aatsipp plan --map ${rosmap} --task ${OMPL_AATSIPP_DATA_DIR}/aa-sipp-m/task_example.xml)
  set_tests_properties(cli_plan_takes_a_ros_map PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "cost: +96.166522 s \\(arrival time\\), 4 waypoints.*verified: +valid")
  add_test(NAME cli_plan_refuses_a_rotated_ros_map
    COMMAND aatsipp plan --map ${PROJECT_SOURCE_DIR}/tests/bad_inputs/rosmap/rotated_origin.yaml
      --task ${OMPL_AATSIPP_DATA_DIR}/aa-sipp-m/task_example.xml)
  set_tests_properties(cli_plan_refuses_a_rotated_ros_map PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "aatsipp: error: [^\n]*rotated_origin.yaml:3: 'origin.yaw' = '1.5708': a rotated map is not supported")
  add_test(NAME cli_generate_takes_a_ros_map
    COMMAND aatsipp generate --map ${rosmap} --obstacles 4 --tasks 2 --output ${CMAKE_CURRENT_BINARY_DIR}/rosmap-generated)
  set_tests_properties(cli_generate_takes_a_ros_map PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "4 obstacles planned in [0-9.]+ s .*2 tasks written to")
  # An agent that does not fit at its start: named with its file, before anything is planned.
  add_test(NAME cli_prioritized_names_an_agent_that_does_not_fit
    COMMAND aatsipp prioritized ${PROJECT_SOURCE_DIR}/tests/bad_inputs/aasippm/agent_too_big.xml)
  set_tests_properties(cli_prioritized_names_an_agent_that_does_not_fit PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "aatsipp: error: [^\n]*agent_too_big.xml: agent 0: robot of radius 0.8 m does not fit at robot.start \\(col 0, row 3\\)")
  # The paper's set-up with the obstacles planned in another of AA-SIPP-m's orders; an order
  # it does not know is refused by name.
  add_test(NAME cli_generate_plans_the_obstacles_in_the_order_asked
    COMMAND aatsipp generate --map ${OMPL_AATSIPP_DATA_DIR}/warehouse-70x46.xml --obstacles 16 --tasks 2
      --order shortest_first --output ${CMAKE_CURRENT_BINARY_DIR}/generated)
  set_tests_properties(cli_generate_plans_the_obstacles_in_the_order_asked PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "16 obstacles planned in [0-9.]+ s \\(1 prioritized calls, 0 searched again\\), 2 tasks written to")
  add_test(NAME cli_generate_refuses_an_unknown_order
    COMMAND aatsipp generate --map ${OMPL_AATSIPP_DATA_DIR}/warehouse-70x46.xml --order lifo --output ${CMAKE_CURRENT_BINARY_DIR}/refused)
  set_tests_properties(cli_generate_refuses_an_unknown_order PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "--order: lifo not in {fifo,shortest_first,longest_first,random}")
  # The README's demo on the bundled scenario. The paper's pairing as published grazes the
  # obstacles; the default pairing (planned with the controller's timing, followed with
  # feed-forward) keeps clear of them and within the limits; --compare prints both side by side.
  add_test(NAME cli_run_demo_as_published_reports_its_contacts
    COMMAND aatsipp run ${OMPL_AATSIPP_DATA_DIR}/warehouse-demo.json --paper --output ${CMAKE_CURRENT_BINARY_DIR}/demo)
  set_tests_properties(cli_run_demo_as_published_reports_its_contacts PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "collisions: +[1-9][0-9]* \\(min dynamic clearance -0\\.0[0-9]+ m.*success: +no")
  add_test(NAME cli_run_demo_tracking_aware_is_collision_free
    COMMAND aatsipp run ${OMPL_AATSIPP_DATA_DIR}/warehouse-demo.json --output ${CMAKE_CURRENT_BINARY_DIR}/demo_tracking_aware)
  set_tests_properties(cli_run_demo_tracking_aware_is_collision_free PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "limits: +reference \\|v\\| 1\\.000, \\|a\\| 5\\.000; executed \\|v\\| 1\\.000, \\|a\\| 5\\.000 \\(limits 1, 5\\)\ncollisions: +0 .*success: +yes \\(collision-free\\)")
  # The flags that selected the default pairing before it was the default still select it.
  add_test(NAME cli_run_demo_old_tracking_aware_flags_run_the_default
    COMMAND aatsipp run ${OMPL_AATSIPP_DATA_DIR}/warehouse-demo.json --tracking-aware --feed-forward)
  set_tests_properties(cli_run_demo_old_tracking_aware_flags_run_the_default PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "inflate=0\\.001 acceleration=5\n.*feed_forward=1.*collisions: +0 .*success: +yes \\(collision-free\\)")
  add_test(NAME cli_run_demo_compares_both_pairings
    COMMAND aatsipp run ${OMPL_AATSIPP_DATA_DIR}/warehouse-demo.json --compare --output ${CMAKE_CURRENT_BINARY_DIR}/demo_compare)
  set_tests_properties(cli_run_demo_compares_both_pairings PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "wrote [^\n]*demo_compare/paper/execution.json\n\npairing +arrival +collisions +deepest +reference \\|v\\|, \\|a\\| +executed \\|v\\|, \\|a\\| +within 1 m/s, 5 m/s\\^2\ntracking-aware +[0-9.]+ s +0 +0\\.0000 m +1\\.000, 5\\.000 +1\\.000, 5\\.000 +yes\npaper +[0-9.]+ s +[1-9][0-9]* +0\\.0[0-9]+ m +[0-9.]+, [0-9.]+ +[0-9.]+, [0-9.]+ +no\n")
  add_test(NAME cli_run_paper_refuses_the_default_pairings_flags
    COMMAND aatsipp run ${OMPL_AATSIPP_DATA_DIR}/warehouse-demo.json --paper --tracking-aware)
  set_tests_properties(cli_run_paper_refuses_the_default_pairings_flags PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "aatsipp: error: --paper runs the paper's pairing [^\n]*; --tracking-aware belongs to the default pairing")
endif()

# The closed loop (aatsipp run --online): a delayed world, replanned and collision-free on the
# bundled scenario; execution.json carries the replanning record; bad values refused by name.
if(TARGET aatsipp)
  set(online_out ${CMAKE_CURRENT_BINARY_DIR}/online_delay)
  add_test(NAME cli_run_online_delay_replans_and_arrives
    COMMAND aatsipp run ${OMPL_AATSIPP_DATA_DIR}/warehouse-demo.json --online --disturbance delay:1 --seed 3 --output ${online_out})
  set_tests_properties(cli_run_online_delay_replans_and_arrives PROPERTIES LABELS cli FIXTURES_SETUP online_out
    PASS_REGULAR_EXPRESSION "online: +disturbance delay:1, seed 3, sensor 10 Hz.*replans: +[1-9][0-9]* \\(.*, 0 unverified\nlatency: +p50 [0-9.]+ ms, p99 [0-9.]+ ms, max [0-9.]+ ms \\(CPU: p50 [0-9.]+ ms, p99 [0-9.]+ ms, max [0-9.]+ ms\\)\narrival: +arrived.*collisions: +0 with the true motion.*success: +yes")
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_FOUND)
    add_test(NAME cli_run_online_writes_the_replanning_record
      COMMAND ${Python3_EXECUTABLE} -c "import json,sys; j=json.load(open(sys.argv[1])); r=j['replanning']; assert j['summary']['success'] is True, j['summary']; assert r['count'] >= 1 and r['count'] == len(r['plans']) - 1, r['count']; assert sum(r['reasons'].values()) == r['count']; assert r['latency_ms']['p50'] <= r['latency_ms']['p99'] <= r['latency_ms']['max']; assert all(p['verified'] for p in r['plans'] if p['solved']); assert j['collision']['collisions'] == []; print('replanning record ok')" ${online_out}/execution.json)
    set_tests_properties(cli_run_online_writes_the_replanning_record PROPERTIES LABELS cli FIXTURES_REQUIRED online_out
      PASS_REGULAR_EXPRESSION "replanning record ok")
    # The animation page beside it: the true and the predicted disk of every obstacle, every
    # planner call marked on the map and on the timeline.
    add_test(NAME cli_run_online_writes_the_animation_page
      COMMAND ${Python3_EXECUTABLE} -c "import json,re,sys; j=json.load(open(sys.argv[1])); h=open(sys.argv[2]).read(); n=len(j['replanning']['plans']); o=len(re.findall(r'<circle class=\"obstacle\"', h)); assert o == 128, o; assert len(re.findall(r'<circle class=\"obstacle-predicted\" id=\"predicted-', h)) == o; m=re.findall(r'<g class=\"replan\" id=\"replan-[0-9]+\" data-time=\"[0-9.]+\" data-reason=\"([a-z_]+)\"', h); assert len(m) == n and m[0] == 'initial', m; assert len(re.findall(r'<rect class=\"replan\" id=\"replan-tick-', h)) == n; print('animation page ok,', n, 'planner calls')" ${online_out}/execution.json ${online_out}/animation.html)
    set_tests_properties(cli_run_online_writes_the_animation_page PROPERTIES LABELS cli FIXTURES_REQUIRED online_out
      PASS_REGULAR_EXPRESSION "animation page ok, [2-9][0-9]* planner calls")
  endif()
  foreach(bad "wind:2;unknown name 'wind' \\(known: none, executed, delay, speed, noise\\)"
              "delay:nan;value 'nan' is not finite"
              "delay;delay needs a value, delay:VALUE \\(seconds\\)"
              "speed:1.5;value 1.5 must be below 1"
              "noise:-0.1;value -0.1 is negative")
    list(GET bad 0 value)
    list(GET bad 1 message)
    string(MAKE_C_IDENTIFIER "${value}" name)
    add_test(NAME cli_run_online_refuses_disturbance_${name}
      COMMAND aatsipp run ${OMPL_AATSIPP_DATA_DIR}/warehouse-demo.json --online --disturbance ${value})
    set_tests_properties(cli_run_online_refuses_disturbance_${name} PROPERTIES LABELS cli
      PASS_REGULAR_EXPRESSION "aatsipp: error: disturbance '${value}': ${message}")
  endforeach()
  add_test(NAME cli_run_online_options_need_online
    COMMAND aatsipp run ${OMPL_AATSIPP_DATA_DIR}/warehouse-demo.json --disturbance delay:1)
  set_tests_properties(cli_run_online_options_need_online PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "aatsipp: error: --disturbance belongs to the closed loop: add --online")
  add_test(NAME cli_run_online_refuses_the_papers_pairing
    COMMAND aatsipp run ${OMPL_AATSIPP_DATA_DIR}/warehouse-demo.json --online --paper)
  set_tests_properties(cli_run_online_refuses_the_papers_pairing PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "aatsipp: error: --online plans tracking-aware with its own margin; --paper cannot be combined with it")
  add_test(NAME cli_run_online_refuses_a_negative_seed
    COMMAND aatsipp run ${OMPL_AATSIPP_DATA_DIR}/warehouse-demo.json --online --seed -3)
  set_tests_properties(cli_run_online_refuses_a_negative_seed PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "aatsipp: error: --seed -3: give a number >= 0")
  add_test(NAME cli_run_online_refuses_a_zero_sensor_rate
    COMMAND aatsipp run ${OMPL_AATSIPP_DATA_DIR}/warehouse-demo.json --online --sensor-rate 0)
  set_tests_properties(cli_run_online_refuses_a_zero_sensor_rate PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "aatsipp: error: --sensor-rate 0.000000: give a positive number of readings per second")
endif()

# The version: the library's, from project(... VERSION), with the OMPL it was built against.
if(TARGET aatsipp)
  string(REPLACE "." "\\." version_re "${PROJECT_VERSION}")
  add_test(NAME cli_version_prints_the_library_version COMMAND aatsipp --version)
  set_tests_properties(cli_version_prints_the_library_version PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "^aatsipp ${version_re} \\(OMPL [0-9]+\\.[0-9]+\\.[0-9]+\\)\n$")
endif()

# Exit codes (docs/command-line.md) with the message that explains them: a wrapper prints the
# code after the command's own output.
if(TARGET aatsipp)
  function(aatsipp_exit_test name code pattern)
    add_test(NAME ${name} COMMAND sh -c "\"$0\" \"$@\"; echo \"exit code $?\"" $<TARGET_FILE:aatsipp> ${ARGN})
    set_tests_properties(${name} PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "${pattern}.*exit code ${code}\n")
  endfunction()
  set(demo ${OMPL_AATSIPP_DATA_DIR}/warehouse-demo.json)
  set(plans ${CMAKE_CURRENT_SOURCE_DIR}/plans)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/exit_codes)
  file(MAKE_DIRECTORY ${out})

  # --dive-window: 0 and inf hold (no dives, the whole bound); negative, NaN and text are refused.
  foreach(window 0 inf)
    aatsipp_exit_test(cli_plan_solves_with_dive_window_${window} 0 "status: +Exact solution" plan ${demo} --dive-window ${window})
  endforeach()
  foreach(window -1 nan abc)
    string(MAKE_C_IDENTIFIER "${window}" name)
    aatsipp_exit_test(cli_plan_refuses_dive_window_${name} 2
      "--dive-window: ${window} is not a number of seconds >= 0 \\(inf for the whole arrival bound\\)" plan ${demo}
      --dive-window ${window})
  endforeach()

  # execute and render check the plan against the scenario first: a rejected plan is refused
  # with the verifier's message and code 4, never executed or drawn.
  foreach(plan outside_the_grid starts_at_minus_5_s far_waypoint)
    aatsipp_exit_test(cli_execute_refuses_plan_${plan} 4
      "aatsipp: error: [^\n]*${plan}.plan.json: the verifier rejects the plan \\([0-9]+ violations?\\), first: "
      execute ${demo} --plan ${plans}/${plan}.plan.json)
    aatsipp_exit_test(cli_render_refuses_plan_${plan} 4 "the verifier rejects the plan"
      render ${demo} --plan ${plans}/${plan}.plan.json --output ${out}/render_${plan})
  endforeach()
  aatsipp_exit_test(cli_verify_rejects_with_code_4 4 "verified: +INVALID" verify ${demo} --plan ${plans}/outside_the_grid.plan.json)

  # Waits of 1e5 s, 9.9e5 s and 1e9 s (the time horizon) execute: the grid is capped, the wait is
  # crossed in closed form, the report is written; render draws the longest.
  foreach(wait 1e5 9.9e5 1e9)
    string(MAKE_C_IDENTIFIER "${wait}" name)
    aatsipp_exit_test(cli_execute_runs_a_wait_of_${name}_s 0
      "verified: +valid.*samples: +[0-9]+, every [0-9.]+ s: the plan is longer than --max-samples 100000.*success: +yes.*wrote [^\n]*wait_${name}.json"
      execute ${plans}/long_wait.scenario.json --plan ${plans}/wait_${wait}_s.plan.json --json ${out}/wait_${name}.json)
  endforeach()
  aatsipp_exit_test(cli_render_draws_a_wait_of_1e9_s 0 "success: +yes.*wrote [^\n]*animation.html"
    render ${plans}/long_wait.scenario.json --plan ${plans}/wait_1e9_s.plan.json --output ${out}/render_wait_1e9)

  # An obstacle parks on the goal for 1e8 s: the closed loop's work follows the plan's pieces
  # (the monitor skips stretches where nothing approaches), and the robot gives up at the
  # default 600 s of simulated time instead of waiting it out reading by reading.
  aatsipp_exit_test(cli_run_online_gives_up_on_a_goal_parked_for_1e8_s 1
    "plan: +found, arrival 100000001.[0-9]+ s.*arrival: +not arrived at 600.000 s.*collisions: +0 with the true motion.*success: +no"
    run ${plans}/parked_on_goal.scenario.json --online --disturbance delay:1 --output ${out}/parked_on_goal)
  set_tests_properties(cli_run_online_gives_up_on_a_goal_parked_for_1e8_s PROPERTIES TIMEOUT 120)

  # A robot in a dead end that an obstacle drives into and holds for 150 s: no plan exists at
  # first, the robot tries again at every reading until the obstacle leaves, then arrives; the
  # contact is named unavoidable, and the animation page takes the record of every call.
  aatsipp_exit_test(cli_run_online_retries_until_a_dead_end_is_free 3
    "plan: +none.*arrival: +arrived at 15[0-9.]+ s.*depth 1.0000 m: unavoidable.*wrote [^\n]*animation.html"
    run ${plans}/run_over_in_a_dead_end.scenario.json --online --disturbance delay:1 --output ${out}/dead_end)

  # `run --online` on a bundled scenario under a disturbance: the replans the regex names, and
  # the run collision-free with the true motion and arrived.
  # Further arguments go to `aatsipp run` as they are.
  function(aatsipp_online_test name scenario disturbance seed amax replans)
    aatsipp_exit_test(${name} 0 "${replans}.*collisions: +0 with the true motion.*success: +yes"
      run ${plans}/${scenario}.scenario.json --online --disturbance ${disturbance} --seed ${seed} --a-max ${amax}
      ${ARGN} --output ${out}/${scenario})
  endfunction()

  # Task 13 of the paper's set (aatsipp generate --map data/warehouse-70x46.xml --obstacles 128,
  # seed 1) under speed:0.2, seed 14: at 2.1 s no plan starts from the end of the robot's long
  # any-angle move (a conflict beyond it), so the robot brakes on its line and goes on from there
  # collision-free; carried to the move's end, it is run over where it stands.
  aatsipp_online_test(cli_run_online_brakes_off_the_grid_when_no_plan_starts_at_the_moves_end no_plan_from_the_moves_end speed:0.2 14 8
    "conflict_ahead at 2.1 s, braking_off_grid at 2.1 s")

  # Task 22 of the same set under delay:1, seed 23, a_max 8: at 0.1 and 0.2 s no plan starts from
  # the end of the robot's first action for a conflict 58 s ahead, so the plan in force is kept
  # (it keeps the margin until then) and a plan is found at 0.3 s; stopped at the action's end
  # instead, the robot is run over there by an obstacle that leaves beside its start.
  aatsipp_online_test(cli_run_online_keeps_the_plan_in_force_when_no_plan_starts_before_a_distant_conflict distant_conflict_without_a_plan delay:1 23 8
    "conflict_ahead at 0.1 s, conflict_ahead at 0.2 s, conflict_ahead at 0.3 s")

  # Task 21 of the same set under delay:1, seed 1022, a_max 5: at 1.0 s a conflict lies in the
  # robot's long move and no plan starts from the nearest stop on its line, so the robot brakes to
  # the nearest stop where resting keeps the margin and plans again from there (1.1 s); carried on
  # to the move's end, it runs into an obstacle resting on its way.
  aatsipp_online_test(cli_run_online_stops_on_its_line_when_no_plan_starts_at_the_nearest_stop no_plan_from_the_off_grid_stop delay:1 1022 5
    "braking_off_grid at 1.0 s, conflict_ahead at 1.1 s")

  # Task 27 of the same set under executed, seed 28, a_max 5: obstacle '30' starts late from its
  # wait at (57.5, 13.5) (its controller lags), within the prediction's position tolerance, while
  # the robot's plan keeps 0.071 m and passes just behind where it should be. The readings show it
  # still there at 40.2 s and the robot brakes; checked against the prediction alone, the conflict
  # is seen at 40.4 s, after the contact at 40.37 s. Searched without focal dives, as the case was
  # found: with them the robot's earlier plans differ and it passes there another way.
  aatsipp_online_test(cli_run_online_brakes_for_what_the_readings_show behind_its_schedule_when_the_robot_passes executed 28 5
    "braking_off_grid at 40.2 s" --dive-window 0)

  # Set task 46 under speed:0.2 (seed 47, a_max 5): waiting at a cell at 28.1 s, the robot finds no
  # plan from the wait's end, where a faster obstacle closes its way out, and leaves now instead.
  aatsipp_online_test(cli_run_online_leaves_its_wait_before_the_way_closes leaves_its_wait_before_the_way_closes speed:0.2 47 5
    "conflict_ahead at 28.1 s, conflict_ahead at 28.1 s\\)")

  # Set task 22 under speed:0.2 (seed 2023, a_max 5): at 2.9 s a faster obstacle is seen to come
  # for the cell centre the robot could brake at, and no plan starts there; running on keeps
  # contact-free, by the prediction, and the robot passes ahead of it.
  aatsipp_online_test(cli_run_online_runs_on_past_a_stop_in_the_way runs_on_past_a_stop_in_the_way speed:0.2 2023 5
    "braking_stop at 2.9 s")

  # A valid plan executed and its report written; then the write errors: /dev/full, a folder
  # that does not exist, one path for two outputs, an output that is the input.
  add_test(NAME cli_exit_codes_plan_the_demo COMMAND aatsipp plan ${demo} -o ${out}/demo.plan.json)
  set_tests_properties(cli_exit_codes_plan_the_demo PROPERTIES LABELS cli FIXTURES_SETUP demo_plan)
  # The demo planned as the paper plans it grazes the obstacles when executed: a collision is code 3.
  aatsipp_exit_test(cli_execute_collision_exits_3 3 "verified: +valid.*success: +no.*wrote [^\n]*demo.csv"
    execute ${demo} --plan ${out}/demo.plan.json --csv ${out}/demo.csv)
  aatsipp_exit_test(cli_execute_reports_a_full_disk 5 "aatsipp: error: /dev/full: cannot write file: No space left on device"
    execute ${demo} --plan ${out}/demo.plan.json --csv /dev/full)
  aatsipp_exit_test(cli_execute_reports_an_unwritable_folder 5
    "aatsipp: error: [^\n]*no-such-folder/r.json: cannot write file: cannot create a temporary file in [^\n]*no-such-folder: No such file or directory"
    execute ${demo} --plan ${out}/demo.plan.json --json ${out}/no-such-folder/r.json)
  aatsipp_exit_test(cli_execute_refuses_one_path_for_csv_and_json 2
    "aatsipp: error: --json [^\n]*same.out and --csv [^\n]*same.out are one file: give each output a path of its own"
    execute ${demo} --plan ${out}/demo.plan.json --csv ${out}/same.out --json ${out}/same.out)
  file(COPY ${demo} DESTINATION ${out}/input)
  aatsipp_exit_test(cli_plan_refuses_to_overwrite_its_input 2
    "aatsipp: error: -o [^\n]*warehouse-demo.json is the input scenario [^\n]*warehouse-demo.json: an output never replaces an input"
    plan ${out}/input/warehouse-demo.json -o ${out}/input/../input/warehouse-demo.json)
  aatsipp_exit_test(cli_plan_reports_a_full_disk 5 "/dev/full: cannot write file: No space left on device" plan ${demo} -o /dev/full)
  foreach(t cli_execute_collision_exits_3 cli_execute_reports_a_full_disk cli_execute_reports_an_unwritable_folder
            cli_execute_refuses_one_path_for_csv_and_json)
    set_tests_properties(${t} PROPERTIES FIXTURES_REQUIRED demo_plan)
  endforeach()

  # run follows execute: a collision is code 3.
  aatsipp_exit_test(cli_run_collision_exits_3 3 "success: +no" run ${demo} --paper)
  # --compare answers for the default pairing: the paper's collisions on the demo are in the table only.
  aatsipp_exit_test(cli_run_compare_exits_with_the_default_pairing 0 "paper +[0-9.]+ s +[1-9]" run ${demo} --compare)
  # --step beyond the sample spacing is refused, not cut to it.
  aatsipp_exit_test(cli_execute_refuses_step_100 2
    "aatsipp: error: --step 100[^\n]* is longer than --sample-step 0.01[^\n]*: each RK4 step ends by the next sample; give --step <= --sample-step"
    run ${demo} --step 100)
  # A run folder holds one run: an earlier run's report is removed before the new run starts,
  # also when the new run then fails; files the run does not write stay.
  add_test(NAME cli_run_folder_holds_one_run
    COMMAND sh -c "mkdir -p \"$1\" && echo stale > \"$1/execution.csv\" && echo mine > \"$1/notes.txt\" && \"$0\" run \"$2\" --output \"$1\"; test ! -e \"$1/execution.csv\" && test -e \"$1/notes.txt\" && echo folder clean"
      $<TARGET_FILE:aatsipp> ${out}/run_folder ${out}/no-such-scenario.json)
  set_tests_properties(cli_run_folder_holds_one_run PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "folder clean")
endif()

# A split AA-SIPP-m instance is held to loadScenario's rules: two obstacles with one id are refused.
if(TARGET aatsipp)
  aatsipp_exit_test(cli_split_instance_refuses_repeated_obstacle_ids 2
    "aatsipp: error: [^\n]*duplicate_ids_obstacles.xml: obstacles 0 and 1 have the same id '0'"
    plan --map ${OMPL_AATSIPP_DATA_DIR}/aa-sipp-m/map_example.xml --task ${OMPL_AATSIPP_DATA_DIR}/aa-sipp-m/task_example.xml
    --obstacles ${CMAKE_CURRENT_SOURCE_DIR}/split/duplicate_ids_obstacles.xml)
endif()
