import os
from glob import glob

from setuptools import find_packages, setup

package_name = 'vessel_sim'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    package_data={package_name: ['dds/*.xml']},
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        (os.path.join('share', package_name, 'params'), glob('params/*.yaml')),
        (os.path.join('share', package_name, 'scenarios'), glob('scenarios/*.yaml')),
        (os.path.join('share', package_name, 'campaigns'), glob('campaigns/*.yaml')),
        (os.path.join('share', package_name, 'layouts'), glob('layouts/*.json')),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    description='Vessel models, sensors, plant, recorder and player of the marine vessel emulator',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'plant = vessel_sim.nodes.plant:main',
            'recorder = vessel_sim.nodes.recorder:main',
            'player = vessel_sim.nodes.player:main',
            'manoeuvre = vessel_sim.nodes.manoeuvre:main',
            'container = vessel_sim.nodes.container:main',
        ],
        # the vessels, sensors and laws a run can name (vessel_sim/registry.py): a vessel's
        # manifest, a sensor class by its type, an executable's Law (loaded without rclpy)
        'vessel_sim.plugins': [
            'vessel.rov = vessel_sim.vessels.rov:VESSEL',
            'vessel.submarine = vessel_sim.vessels.submarine:VESSEL',
            'vessel.ship = vessel_sim.vessels.ship:VESSEL',
            'vessel.hydrofoil = vessel_sim.vessels.hydrofoil:VESSEL',
            'sensor.imu = vessel_sim.sensors.imu:Imu',
            'sensor.pressure = vessel_sim.sensors.pressure:Pressure',
            'sensor.dvl = vessel_sim.sensors.dvl:Dvl',
            'sensor.range = vessel_sim.sensors.range_sensor:RangeSensor',
            'sensor.gnss = vessel_sim.sensors.gnss:Gnss',
            'sensor.anemometer = vessel_sim.sensors.anemometer:Anemometer',
            'law.manoeuvre = vessel_sim.runtime.manoeuvre_driver:ManoeuvreDriver',
        ],
    },
)
