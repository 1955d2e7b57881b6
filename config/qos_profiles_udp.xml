<?xml version="1.0" encoding="UTF-8" ?>
<!-- QoS of every topic kind of the IFOM fleet simulator. The table that says why each
     choice was made is docs/topics.md. Loaded by ifom::dds::Participant (common/dds)
     before any entity is created. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <!-- UDP only: begin. config/qos_profiles_udp.xml is config/qos_profiles.xml with
         these marked blocks (a test compares them): the processes talk over UDPv4
         alone, without shared memory, which does not cross hosts (docs/deployment.md). -->
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>ifom_udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>
    <!-- UDP only: end -->
    <participant profile_name="ifom_participant" is_default_profile="true">
      <rtps>
        <!-- UDP only: begin -->
        <userTransports><transport_id>ifom_udp</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <!-- UDP only: end -->
        <!-- Participant lease: infinite. Fast DDS 2.9 aborts on an assertion in
             PDP::check_remote_participant_liveliness when a remote participant's lease
             is checked while its proxy is being removed: with a 4 s lease at the end of
             every run, with the default 20 s lease in runs of 30 and more participants on
             two loaded cores (eight vehicles), mid-run. Nothing here relies on the lease:
             a participant that stops answering is found by the lock-step waits (step
             timeout) and named in the FAULT. -->
        <builtin>
          <discovery_config>
            <leaseDuration><sec>DURATION_INFINITY</sec></leaseDuration>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- Lock-step samples (vehicle state, sensors, commands, V2V): every sample of
         every step must arrive, in order, also at a reader that matched late. KEEP_LAST
         1000 per instance: a reader may lag 1000 steps (10 s simulated at 10 ms) before
         it loses a sample, and then its lock-step wait reports a fault. KEEP_ALL (flow
         control) was tried: with three vehicles its cost per step grew with the run's
         length in Fast DDS 2.9 (5 ms to 70 ms per step over 11,000 steps). -->
    <data_writer profile_name="step_data_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1000</depth></historyQos>
        <resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>1000</max_samples_per_instance><allocated_samples>64</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>10</sec></max_blocking_time>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod>
        <nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay>
      </times>
    </data_writer>
    <data_reader profile_name="step_data_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1000</depth></historyQos>
        <resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>1000</max_samples_per_instance><allocated_samples>64</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times>
        <heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay>
      </times>
    </data_reader>

    <!-- Commands and plans a late or restarted process must see (operation commands,
         route requests, switch states, forecasts): the last value per instance. -->
    <data_writer profile_name="durable_state_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
    </data_writer>
    <data_reader profile_name="durable_state_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <!-- Events and participant status: an operator that joins late sees the recent
         history; liveliness tells a monitor when a participant has gone. -->
    <data_writer profile_name="event_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>256</depth></historyQos>
        <resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>4</sec></lease_duration>
          <announcement_period><sec>1</sec></announcement_period>
        </liveliness>
      </qos>
    </data_writer>
    <data_reader profile_name="event_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>256</depth></historyQos>
        <resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>4</sec></lease_duration>
        </liveliness>
      </qos>
    </data_reader>

    <!-- Operator monitors (tools/monitor): readers no node waits for, of the samples
         that come often (states, statuses) and of the events. BEST_EFFORT: a reliable
         writer sends them each sample once, repairs nothing for them and does not wait
         for their acknowledgment (they give none) at the end of a run. VOLATILE: they
         get what is written after they joined (Fast DDS 2.9 did not give a best-effort
         transient-local reader the writer's history in our component test); KEEP_LAST 1
         per instance for the latest state or status, 256 for the events. A monitor
         reads the orders and the capacity (rare, needed as in force when it joins) with
         durable_state_reader. No writer profile: a monitor writes nothing. -->
    <data_reader profile_name="monitor_latest_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>
    <data_reader profile_name="monitor_event_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>256</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>

    <!-- Fast DDS statistics writers (the launcher's statistics option, FASTDDS_STATISTICS;
         tools/stats/README.md): every participant's statistics DataWriters take this
         profile (Fast DDS 2.9.1's name for it) instead of their built-in QoS (reliable,
         transient local, KEEP_LAST 10, pull mode: fastdds.push_mode false), with which
         ifom_stats got 1 latency sample of the sensors (727 DATA per second) in a 27 s
         one_vehicle run. BEST_EFFORT and
         VOLATILE: each statistics sample is sent once, nothing is repaired or
         acknowledged; ASYNCHRONOUS: it is sent by the writer's thread, off the node's
         step; KEEP_LAST 100 per instance (a writer-reader pair, an entity). ifom_stats
         reads them with monitor_event_reader and monitor_latest_reader. -->
    <data_writer profile_name="GENERIC_STATISTICS_PROFILE">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>100</depth></historyQos>
        <resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>100</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <publishMode><kind>ASYNCHRONOUS</kind></publishMode>
      </qos>
    </data_writer>
  </profiles>
</dds>
