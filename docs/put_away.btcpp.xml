<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <BehaviorTree ID="close">
    <Close />
  </BehaviorTree>
  <BehaviorTree ID="move_to">
    <MoveTo />
  </BehaviorTree>
  <BehaviorTree ID="open">
    <Open />
  </BehaviorTree>
  <BehaviorTree ID="pick_up">
    <Fallback>
      <Effects name="at(gripper, {x}); holding(gripper, {x})" _failureIf="redo==true" />
      <Sequence>
        <SubTree ID="open" g="your gripper" />
        <SubTree ID="move_to" target="{x}" />
        <SubTree ID="close" g="your gripper" />
        <SubTree ID="move_to" target="home" />
      </Sequence>
    </Fallback>
  </BehaviorTree>
  <BehaviorTree ID="put_away">
    <Sequence>
      <SubTree ID="pick_up" x="{x}" />
      <Fallback>
        <Inverter>
          <Check name="Assert(&quot;{x}&quot;, &quot;red&quot;)" />
        </Inverter>
        <SubTree ID="put_in" x="{x}" y="the bin" />
      </Fallback>
      <Fallback>
        <Inverter>
          <Check name="Assert(&quot;{x}&quot;, &quot;blue&quot;)" />
        </Inverter>
        <SubTree ID="put_in" x="{x}" y="the box" />
      </Fallback>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="put_in">
    <Fallback>
      <Effects name="not holding(gripper, {x}); in({x}, {y})" _failureIf="redo==true" />
      <Sequence>
        <Preconditions name="holding(gripper, {x})" />
        <SubTree ID="move_to" target="{y}" />
        <SubTree ID="open" g="your gripper" />
        <SubTree ID="move_to" target="home" />
      </Sequence>
    </Fallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="Check">
      <MetadataFields>
        <Metadata description="a condition on the world ('if it is red')" />
        <Metadata name="condition" />
      </MetadataFields>
    </Condition>
    <Condition ID="Effects">
      <MetadataFields>
        <Metadata description="a method's effects: the work is skipped if true" />
        <Metadata name="atoms" />
      </MetadataFields>
    </Condition>
    <Condition ID="Holds">
      <MetadataFields>
        <Metadata description="ground atoms that must hold (no planning)" />
        <Metadata name="atoms" />
      </MetadataFields>
    </Condition>
    <Action ID="Preconditions">
      <MetadataFields>
        <Metadata description="a method's preconditions; when unmet, plans and runs the plan (Resolution, Planner)" />
        <Metadata name="atoms" />
      </MetadataFields>
    </Action>
    <Action ID="WaitFor">
      <MetadataFields>
        <Metadata description="a trigger's condition: RUNNING until it holds of something new, whose id it writes" />
        <Metadata name="wait" />
      </MetadataFields>
    </Action>
    <Action ID="GiveUp">
      <MetadataFields>
        <Metadata description="a trigger's body failed on this referent" />
        <Metadata name="pointer" />
      </MetadataFields>
    </Action>
    <Action ID="Deadline">
      <MetadataFields>
        <Metadata description="RUNNING until that many seconds have passed" />
        <Metadata name="seconds" />
      </MetadataFields>
    </Action>
    <Action ID="NextTick">
      <MetadataFields>
        <Metadata description="RUNNING once, then SUCCESS: ends each run of a loop (lingua runs a loop once a tick)" />
      </MetadataFields>
    </Action>
    <Action ID="Tell">
      <MetadataFields>
        <Metadata description="a fact told to the robot ('the block is red')" />
        <Metadata name="condition" />
      </MetadataFields>
    </Action>
    <Action ID="Prohibit">
      <MetadataFields>
        <Metadata description="'do not A': A is refused from now on" />
        <Metadata name="task" />
      </MetadataFields>
    </Action>
    <Action ID="UnknownTask">
      <MetadataFields>
        <Metadata description="a task no method is known for yet (fails)" />
        <Metadata name="task" />
      </MetadataFields>
    </Action>
    <Action ID="Close">
      <input_port name="g" type="gripper" default="{g}">gripper</input_port>
      <MetadataFields>
        <Metadata description="Close the gripper, grasping what is under it." />
      </MetadataFields>
    </Action>
    <Action ID="MoveTo">
      <input_port name="target" type="thing" default="{target}">thing</input_port>
      <MetadataFields>
        <Metadata description="Move the gripper above a thing or place." />
      </MetadataFields>
    </Action>
    <Action ID="Open">
      <input_port name="g" type="gripper" default="{g}">gripper</input_port>
      <MetadataFields>
        <Metadata description="Open the gripper, releasing what it holds." />
      </MetadataFields>
    </Action>
    <Action ID="See">
      <input_port name="x" type="thing" default="{x}">thing</input_port>
      <MetadataFields>
        <Metadata description="Succeed while a matching thing is visible." />
      </MetadataFields>
    </Action>
    <Action ID="Stop">
      <MetadataFields>
        <Metadata description="Stop moving." />
      </MetadataFields>
    </Action>
    <Action ID="Wait">
      <MetadataFields>
        <Metadata description="Do nothing for 1 s (repeated by 'for'/'until')." />
      </MetadataFields>
    </Action>
    <SubTree ID="close">
      <input_port name="g" type="gripper">gripper</input_port>
      <MetadataFields>
        <Metadata description="Close the gripper, grasping what is under it." />
      </MetadataFields>
    </SubTree>
    <SubTree ID="move_to">
      <input_port name="target" type="thing">thing</input_port>
      <MetadataFields>
        <Metadata description="Move the gripper above a thing or place." />
      </MetadataFields>
    </SubTree>
    <SubTree ID="open">
      <input_port name="g" type="gripper">gripper</input_port>
      <MetadataFields>
        <Metadata description="Open the gripper, releasing what it holds." />
      </MetadataFields>
    </SubTree>
    <SubTree ID="pick_up">
      <input_port name="x" type="block">block</input_port>
      <input_port name="redo" type="bool" default="false">do the work although its effects hold (a call a loop repeats, or 'again')</input_port>
      <MetadataFields>
        <Metadata description="Learned from the person: pick up the block." />
        <Metadata words="pick up the block" />
        <Metadata learned="true" />
      </MetadataFields>
    </SubTree>
    <SubTree ID="put_away">
      <input_port name="x" type="block">block</input_port>
      <MetadataFields>
        <Metadata description="Learned from the person: put the block away." />
        <Metadata words="put the block away" />
        <Metadata learned="true" />
      </MetadataFields>
    </SubTree>
    <SubTree ID="put_in">
      <input_port name="x" type="block">block</input_port>
      <input_port name="y" type="container">container</input_port>
      <input_port name="redo" type="bool" default="false">do the work although its effects hold (a call a loop repeats, or 'again')</input_port>
      <MetadataFields>
        <Metadata description="Learned from the person: put the block in the bin." />
        <Metadata words="put the block in the bin" />
        <Metadata learned="true" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
