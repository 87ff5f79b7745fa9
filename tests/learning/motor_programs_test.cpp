// Motor programs compete with a single winner; "cause" enables the causative network.
#include "learning/motor_programs.h"

#include <gtest/gtest.h>

using namespace causact::learning;

TEST(MotorPrograms, SingleWinner) {
  const auto s = selectMotorProgram({0.2, 0.7, 0.6, 0.1});
  EXPECT_EQ(s.winner, MotorProgram::Slap);
  int winners = 0;
  for (double a : s.activity) winners += a > 0 ? 1 : 0;
  EXPECT_EQ(winners, 1);
  EXPECT_EQ(s.activity[1], 1.0);
  EXPECT_EQ(selectMotorProgram({0.5, 0.5, 0.5, 0.5}).winner, MotorProgram::Grasp);  // tie: first
  EXPECT_EQ(selectMotorProgram({NAN, 0.1, 0.0, 0.0}).winner, MotorProgram::Slap);
}

TEST(MotorPrograms, CauseEnablesTheCausativeNetworkNotTheSimpleOne) {
  const auto s = selectMotorProgram({0.3, 0.2, 0.4, 0.9});
  EXPECT_EQ(s.winner, MotorProgram::Cause);
  EXPECT_EQ(s.enabled, EnabledNetwork::CausativeAction);
  for (MotorProgram p : {MotorProgram::Grasp, MotorProgram::Slap, MotorProgram::Punch}) {
    EXPECT_EQ(selectMotorProgram(makeMotorProgramInput(p)).enabled, EnabledNetwork::SimpleAction);
    EXPECT_EQ(selectMotorProgram(makeMotorProgramInput(p)).winner, p);
  }
  EXPECT_FALSE(toSimpleProgram(MotorProgram::Cause).has_value());
  EXPECT_EQ(toSimpleProgram(MotorProgram::Punch), SimpleProgram::Punch);
  EXPECT_EQ(toMotorProgram(SimpleProgram::Slap), MotorProgram::Slap);
}
