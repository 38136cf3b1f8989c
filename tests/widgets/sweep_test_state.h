#pragma once
// A sweep folder for the sweep window's tests: sweep.json and a sweep_state.json of five trials
// (three complete, one pruned, one failed and retried) with importances, as the worker writes it.

#include <QString>

#include "test_files.h"

inline void writeTinySweepState(const QString& dir) {
  writeText(dir + "/sweep.json", R"({"name":"tiny","kind":"sweep","storage":"sqlite:////nowhere/optuna.db"})");
  writeText(
      dir + "/sweep_state.json",
      R"({"name":"tiny","kind":"sweep","direction":"maximize","storage":"sqlite:////nowhere/optuna.db",)"
      R"("objective":"eval_best mean_return","budget":6,"best":3,"written":0,)"
      R"("importances":{"algorithm.learning_rate":0.7,"algorithm.activation_fn":0.3},"trials":[)"
      R"({"number":0,"state":"COMPLETE","value":40.5,"duration":3.5,"run_dir":")" +
          dir.toUtf8() +
          R"(/trials/0000","retry_of":null,"params":{"algorithm.learning_rate":0.001,"algorithm.activation_fn":"tanh"},"intermediate":[[500,20],[1000,40.5]]},)"
          R"({"number":1,"state":"PRUNED","value":12,"duration":1.5,"run_dir":"","retry_of":null,"params":{"algorithm.learning_rate":0.0001,"algorithm.activation_fn":"relu"},"intermediate":[[500,12]]},)"
          R"({"number":2,"state":"FAIL","value":null,"duration":2.0,"run_dir":"","retry_of":null,"params":{"algorithm.learning_rate":0.003,"algorithm.activation_fn":"tanh"},"intermediate":[]},)"
          R"({"number":3,"state":"COMPLETE","value":90,"duration":3.0,"run_dir":"","retry_of":null,"params":{"algorithm.learning_rate":0.002,"algorithm.activation_fn":"relu"},"intermediate":[[500,50],[1000,90]]},)"
          R"({"number":4,"state":"COMPLETE","value":70,"duration":2.5,"run_dir":"","retry_of":2,"params":{"algorithm.learning_rate":0.003,"algorithm.activation_fn":"tanh"},"intermediate":[[500,30],[1000,70]]}]})");
}
