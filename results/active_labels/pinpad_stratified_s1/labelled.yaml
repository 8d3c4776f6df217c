labelled:
- file: pinpad_task00_seed000084.bag
  task: 0
- file: pinpad_task00_seed000094.bag
  task: 0
- file: pinpad_task01_seed000140.bag
  task: 1
- file: pinpad_task01_seed000144.bag
  task: 1
- file: pinpad_task02_seed000289.bag
  task: 2
- file: pinpad_task02_seed000299.bag
  task: 2
- file: pinpad_task03_seed000311.bag
  task: 3
- file: pinpad_task03_seed000353.bag
  task: 3
- file: pinpad_task04_seed000409.bag
  task: 4
- file: pinpad_task04_seed000489.bag
  task: 4
- file: pinpad_task06_seed000648.bag
  task: 6
- file: pinpad_task06_seed000658.bag
  task: 6
- file: pinpad_task07_seed000763.bag
  task: 7
- file: pinpad_task07_seed000785.bag
  task: 7
- file: pinpad_task08_seed000850.bag
  task: 8
- file: pinpad_task08_seed000889.bag
  task: 8
- file: pinpad_task09_seed000942.bag
  task: 9
- file: pinpad_task09_seed000989.bag
  task: 9
- file: pinpad_task10_seed001023.bag
  task: 10
- file: pinpad_task10_seed001082.bag
  task: 10
- file: pinpad_task12_seed001205.bag
  task: 12
- file: pinpad_task12_seed001235.bag
  task: 12
- file: pinpad_task13_seed001307.bag
  task: 13
- file: pinpad_task13_seed001383.bag
  task: 13
- file: pinpad_task14_seed001424.bag
  task: 14
- file: pinpad_task14_seed001457.bag
  task: 14
- file: pinpad_task15_seed001546.bag
  task: 15
- file: pinpad_task15_seed001589.bag
  task: 15
- file: pinpad_task16_seed001612.bag
  task: 16
- file: pinpad_task16_seed001694.bag
  task: 16
- file: pinpad_task17_seed001721.bag
  task: 17
- file: pinpad_task17_seed001774.bag
  task: 17
- file: pinpad_task19_seed001912.bag
  task: 19
- file: pinpad_task19_seed001938.bag
  task: 19
- file: pinpad_task20_seed002022.bag
  task: 20
- file: pinpad_task20_seed002096.bag
  task: 20
- file: pinpad_task21_seed002124.bag
  task: 21
- file: pinpad_task21_seed002163.bag
  task: 21
- file: pinpad_task22_seed002234.bag
  task: 22
- file: pinpad_task22_seed002256.bag
  task: 22
- file: pinpad_task23_seed002327.bag
  task: 23
- file: pinpad_task23_seed002373.bag
  task: 23
- file: pinpad_task25_seed002532.bag
  task: 25
- file: pinpad_task25_seed002594.bag
  task: 25
- file: pinpad_task26_seed002614.bag
  task: 26
- file: pinpad_task26_seed002643.bag
  task: 26
- file: pinpad_task27_seed002739.bag
  task: 27
- file: pinpad_task27_seed002763.bag
  task: 27
- file: pinpad_task28_seed002819.bag
  task: 28
- file: pinpad_task28_seed002892.bag
  task: 28
- file: pinpad_task29_seed002907.bag
  task: 29
- file: pinpad_task29_seed002971.bag
  task: 29
