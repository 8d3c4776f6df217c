labelled:
- file: pinpad_task00_seed000018.bag
  task: 0
- file: pinpad_task00_seed000042.bag
  task: 0
- file: pinpad_task01_seed000109.bag
  task: 1
- file: pinpad_task01_seed000190.bag
  task: 1
- file: pinpad_task02_seed000203.bag
  task: 2
- file: pinpad_task02_seed000219.bag
  task: 2
- file: pinpad_task03_seed000303.bag
  task: 3
- file: pinpad_task03_seed000352.bag
  task: 3
- file: pinpad_task04_seed000430.bag
  task: 4
- file: pinpad_task04_seed000488.bag
  task: 4
- file: pinpad_task06_seed000689.bag
  task: 6
- file: pinpad_task06_seed000694.bag
  task: 6
- file: pinpad_task07_seed000717.bag
  task: 7
- file: pinpad_task07_seed000762.bag
  task: 7
- file: pinpad_task08_seed000814.bag
  task: 8
- file: pinpad_task08_seed000828.bag
  task: 8
- file: pinpad_task09_seed000936.bag
  task: 9
- file: pinpad_task09_seed000993.bag
  task: 9
- file: pinpad_task10_seed001011.bag
  task: 10
- file: pinpad_task10_seed001025.bag
  task: 10
- file: pinpad_task12_seed001233.bag
  task: 12
- file: pinpad_task12_seed001242.bag
  task: 12
- file: pinpad_task13_seed001311.bag
  task: 13
- file: pinpad_task13_seed001354.bag
  task: 13
- file: pinpad_task14_seed001460.bag
  task: 14
- file: pinpad_task14_seed001482.bag
  task: 14
- file: pinpad_task15_seed001505.bag
  task: 15
- file: pinpad_task15_seed001558.bag
  task: 15
- file: pinpad_task16_seed001653.bag
  task: 16
- file: pinpad_task16_seed001696.bag
  task: 16
- file: pinpad_task17_seed001782.bag
  task: 17
- file: pinpad_task17_seed001799.bag
  task: 17
- file: pinpad_task19_seed001937.bag
  task: 19
- file: pinpad_task19_seed001988.bag
  task: 19
- file: pinpad_task20_seed002032.bag
  task: 20
- file: pinpad_task20_seed002062.bag
  task: 20
- file: pinpad_task21_seed002108.bag
  task: 21
- file: pinpad_task21_seed002146.bag
  task: 21
- file: pinpad_task22_seed002207.bag
  task: 22
- file: pinpad_task22_seed002293.bag
  task: 22
- file: pinpad_task23_seed002364.bag
  task: 23
- file: pinpad_task23_seed002399.bag
  task: 23
- file: pinpad_task25_seed002527.bag
  task: 25
- file: pinpad_task25_seed002550.bag
  task: 25
- file: pinpad_task26_seed002654.bag
  task: 26
- file: pinpad_task26_seed002687.bag
  task: 26
- file: pinpad_task27_seed002716.bag
  task: 27
- file: pinpad_task27_seed002747.bag
  task: 27
- file: pinpad_task28_seed002808.bag
  task: 28
- file: pinpad_task28_seed002882.bag
  task: 28
- file: pinpad_task29_seed002907.bag
  task: 29
- file: pinpad_task29_seed002946.bag
  task: 29
